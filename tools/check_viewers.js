#!/usr/bin/env node
// SPDX-License-Identifier: BSD-3-Clause
// Opens swz's files in three.js viewers, in headless Chromium (playwright-core driving Debian's
// /usr/bin/chromium; three, urdf-loader and playwright-core are npm packages that tools/install-deps.sh
// puts in tools/node_modules), and checks what a user would see:
//  - each URDF through urdf-loader at all-zero joints: every mesh loads (package://swz/ resolved against
//    the repository, a ROS package), every joint is at zero, the robot is assembled there (every ball
//    frame on its socket frame) and upright (+Y up, as urdf-loader's examples turn it: the platform frame
//    at the floating joint's origin, 0.9 m above the base);
//  - a glTF/GLB scene through GLTFLoader and an OBJ scene through OBJLoader, both of that URDF's home
//    pose (`swz pose URDF --z 0.9 --scene FILE`): one part per collision shape, named link#index as the
//    URDF's visuals, each where urdf-loader puts that visual (bounding boxes within 1e-5 m), so all three
//    viewers show the same upright robot; the glTF nodes carry their body and link in their extras.
// Prints one line per check; exit 1 when one fails, 2 when the tools are missing.
// Usage: tools/check_viewers.js --urdf URDF [--gltf FILE] [--obj FILE] [--png OUT.png]   (repository root)
'use strict';
const fs = require('fs');
const http = require('http');
const path = require('path');

const ROOT = path.dirname(__dirname);
const MODULES = path.join(__dirname, 'node_modules');
const CHROMIUM = process.env.SWZ_CHROMIUM || '/usr/bin/chromium';

function usage(message) {
  console.error(`check_viewers: ${message}\nusage: tools/check_viewers.js --urdf URDF [--gltf FILE] [--obj FILE] [--png OUT.png]`);
  process.exit(2);
}

const args = {};
for (let k = 2; k < process.argv.length; k += 2) {
  const key = process.argv[k];
  if (!['--urdf', '--gltf', '--obj', '--png'].includes(key)) usage(`unknown option ${key}`);
  if (k + 1 >= process.argv.length) usage(`${key} needs a value`);
  args[key.slice(2)] = path.resolve(process.argv[k + 1]);
}
if (!args.urdf) usage('--urdf is required');
for (const key of ['urdf', 'gltf', 'obj']) {
  if (args[key] && !fs.existsSync(args[key])) usage(`--${key}: ${args[key]} does not exist`);
}
let chromium;
try {
  ({ chromium } = require(path.join(MODULES, 'playwright-core')));
  for (const m of ['three', 'urdf-loader']) fs.accessSync(path.join(MODULES, m, 'package.json'));
} catch (e) {
  console.error('check_viewers: three, urdf-loader or playwright-core is not in tools/node_modules (tools/install-deps.sh)');
  process.exit(2);
}
if (!fs.existsSync(CHROMIUM)) {
  console.error(`check_viewers: no Chromium at ${CHROMIUM} (tools/install-deps.sh installs Debian's chromium)`);
  process.exit(2);
}

// The page's files: the viewer page, three and urdf-loader, the repository as the ROS package swz, and
// the files under test.
const served = { '/urdf': args.urdf, '/scene.gltf': args.gltf, '/scene.obj': args.obj };
if (args.gltf && args.gltf.toLowerCase().endsWith('.glb')) {
  delete served['/scene.gltf'];
  served['/scene.glb'] = args.gltf;
}
const TYPES = { '.js': 'text/javascript', '.html': 'text/html', '.json': 'application/json' };
const PAGE = `<!doctype html><html><head><meta charset="utf-8"><script type="importmap">
{"imports": {"three": "/node_modules/three/build/three.module.js",
 "three/addons/": "/node_modules/three/examples/jsm/",
 "three/examples/jsm/": "/node_modules/three/examples/jsm/",
 "urdf-loader": "/node_modules/urdf-loader/src/URDFLoader.js"}}
</script><script type="module" src="/viewer_page.js"></script></head><body></body></html>`;

function resolveUrl(url) {
  const p = decodeURIComponent(url.split('?')[0]);
  if (p === '/') return { body: PAGE, type: 'text/html' };
  if (p === '/viewer_page.js') return { file: path.join(__dirname, 'viewer_page.js') };
  if (served[p]) return { file: served[p] };
  // A glTF's .bin and an OBJ's .mtl, beside the scene file.
  for (const key of ['gltf', 'obj']) {
    if (args[key] && p.startsWith('/') && !p.slice(1).includes('/')) {
      const companion = path.join(path.dirname(args[key]), p.slice(1));
      if (fs.existsSync(companion)) return { file: companion };
    }
  }
  const roots = [['/node_modules/', MODULES], ['/packages/swz/', ROOT]];
  for (const [prefix, dir] of roots) {
    if (!p.startsWith(prefix)) continue;
    const file = path.normalize(path.join(dir, p.slice(prefix.length)));
    if (file.startsWith(dir + path.sep)) return { file };
  }
  return null;
}

const server = http.createServer((req, res) => {
  const found = resolveUrl(req.url);
  if (found && found.body) {
    res.writeHead(200, { 'Content-Type': found.type });
    res.end(found.body);
    return;
  }
  if (!found || !fs.existsSync(found.file) || !fs.statSync(found.file).isFile()) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { 'Content-Type': TYPES[path.extname(found.file)] || 'application/octet-stream' });
  fs.createReadStream(found.file).pipe(res);
});

let failures = 0;
function check(what, ok, detail = '') {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
  if (!ok) ++failures;
}
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const boxGap = (a, b) => Math.max(dist(a.min, b.min), dist(a.max, b.max));

function compareParts(viewer, urdfParts, parts) {
  const names = Object.keys(parts).sort();
  const expected = Object.keys(urdfParts).sort();
  check(`${viewer}: ${names.length} parts, named as the URDF's ${expected.length} visuals (link#index)`,
        JSON.stringify(names) === JSON.stringify(expected),
        names.filter((n) => !urdfParts[n]).concat(expected.filter((n) => !parts[n])).slice(0, 4).join(', '));
  let worst = 0, where = '';
  for (const name of names) {
    if (!urdfParts[name]) continue;
    const gap = boxGap(parts[name], urdfParts[name]);
    if (gap > worst) [worst, where] = [gap, name];
  }
  check(`${viewer}: every part where urdf-loader shows it (+Y up)`, worst < 1e-5,
        `largest bounding-box difference ${worst.toExponential(2)} m${where ? ` at ${where}` : ''}`);
}

(async () => {
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const origin = `http://127.0.0.1:${server.address().port}`;
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader'],
  });
  try {
    const page = await browser.newPage();
    const console_errors = [];
    page.on('pageerror', (e) => console_errors.push(String(e)));
    await page.goto(`${origin}/`);
    await page.waitForFunction(() => typeof window.checkUrdf === 'function', null, { timeout: 30000 });
    const name = path.basename(args.urdf);
    const urdf = await page.evaluate((u) => window.checkUrdf(u), `${origin}/urdf`);
    check(`urdf-loader read ${name}, every mesh loaded`,
          urdf.errors.length === 0 && Object.values(urdf.parts).every((p) => p.meshes > 0),
          urdf.errors.slice(0, 2).join('; '));
    const moving = Object.entries(urdf.joints).filter(([, j]) => j.type !== 'fixed');
    check(`urdf-loader: its ${moving.length} moving joints are at zero`,
          moving.length === 7 && moving.every(([, j]) => j.value.every((v) => v === 0)),
          moving.map(([n, j]) => `${n} ${j.type}`).slice(0, 2).join(', '));
    let gap = 0;
    for (let i = 1; i <= 3; ++i) {
      const ball = urdf.frames[`leg${i}_ball`], socket = urdf.frames[`platform_socket${i}`];
      gap = Math.max(gap, ball && socket ? dist(ball, socket) : Infinity);
    }
    check('urdf-loader at zero joints: assembled, every ball frame on its socket frame', gap < 1e-9,
          `largest gap ${gap.toExponential(2)} m`);
    const platform = urdf.frames['platform_link'], base = urdf.frames['base_link'];
    check('urdf-loader: upright, the platform frame 0.9 m above the base frame along +Y',
          platform && base && dist(platform, [0, 0.9, 0]) < 1e-9 && dist(base, [0, 0, 0]) < 1e-12,
          platform ? `platform at ${platform.map((v) => v.toFixed(6)).join(', ')}` : 'no platform_link');
    const partNames = Object.keys(urdf.parts);
    console.log(`     ${partNames.length} visuals, robot spans y ${urdf.robot.min[1].toFixed(3)} .. ${urdf.robot.max[1].toFixed(3)} m`);

    if (args.gltf) {
      const ext = args.gltf.toLowerCase().endsWith('.glb') ? 'glb' : 'gltf';
      const gltf = await page.evaluate((u) => window.checkGltf(u), `${origin}/scene.${ext}`);
      compareParts(`GLTFLoader (${path.basename(args.gltf)})`, urdf.parts, gltf.parts);
      const meshNodes = gltf.nodes.filter((n) => n.mesh);
      check('GLTFLoader: every part carries its body and link in its extras',
            meshNodes.length > 0 && meshNodes.every((n) => n.extras && n.extras.body && n.extras.link &&
                                                           n.name.startsWith(`${n.extras.link}#`)));
    }
    if (args.obj) {
      const obj = await page.evaluate((u) => window.checkObj(u), `${origin}/scene.obj`);
      compareParts(`OBJLoader (${path.basename(args.obj)})`, urdf.parts, obj.parts);
    }
    if (args.png) {
      const data = await page.evaluate((u) => window.renderUrdf(u, 960, 720), `${origin}/urdf`);
      fs.writeFileSync(args.png, Buffer.from(data.split(',')[1], 'base64'));
      console.log(`     wrote ${args.png}`);
    }
    check('no error in the page', console_errors.length === 0, console_errors.slice(0, 2).join('; '));
  } finally {
    await browser.close();
    server.close();
  }
  process.exit(failures ? 1 : 0);
})().catch((e) => {
  console.error(`check_viewers: ${e.stack || e}`);
  process.exit(1);
});
