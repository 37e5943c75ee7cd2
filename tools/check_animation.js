#!/usr/bin/env node
// SPDX-License-Identifier: BSD-3-Clause
// Opens `swz plan --html`'s animation in headless Chromium (playwright-core driving Debian's
// /usr/bin/chromium; the page's three.js and urdf-loader, which it loads from unpkg, are served from
// tools/node_modules instead, the versions tools/install-deps.sh installs, so the check runs offline) and
// checks what a user would see:
//  - the page loads with no error (no page error, no console error, every request answered);
//  - at a few times of the trajectory (its CSV, `swz plan --csv`) the robot's active joints are at the
//    trajectory's values there (within 1e-6 rad), and the robot is assembled: every ball frame on its
//    socket frame (within 1e-6 m), so the platform and the passive joints moved with them;
//  - the joints move: their values differ between the first and the last time.
// With --png OUT.png, a screenshot of the page at the middle of the motion.
// Prints one line per check; exit 1 when one fails, 2 when the tools are missing.
// Usage: tools/check_animation.js --html PAGE.html --csv TRAJECTORY.csv [--png OUT.png]   (repository root)
'use strict';
const fs = require('fs');
const http = require('http');
const path = require('path');

const MODULES = path.join(__dirname, 'node_modules');
const CHROMIUM = process.env.SWZ_CHROMIUM || '/usr/bin/chromium';

function usage(message) {
  console.error(`check_animation: ${message}\nusage: tools/check_animation.js --html PAGE.html --csv TRAJECTORY.csv [--png OUT.png]`);
  process.exit(2);
}
const args = {};
for (let k = 2; k < process.argv.length; k += 2) {
  const key = process.argv[k];
  if (!['--html', '--csv', '--png'].includes(key)) usage(`unknown option ${key}`);
  if (k + 1 >= process.argv.length) usage(`${key} needs a value`);
  args[key.slice(2)] = path.resolve(process.argv[k + 1]);
}
if (!args.html || !args.csv) usage('--html and --csv are required');
for (const key of ['html', 'csv']) if (!fs.existsSync(args[key])) usage(`--${key}: ${args[key]} does not exist`);
let chromium;
try {
  ({ chromium } = require(path.join(MODULES, 'playwright-core')));
  for (const m of ['three', 'urdf-loader']) fs.accessSync(path.join(MODULES, m, 'package.json'));
} catch (e) {
  console.error('check_animation: three, urdf-loader or playwright-core is not in tools/node_modules (tools/install-deps.sh)');
  process.exit(2);
}
if (!fs.existsSync(CHROMIUM)) {
  console.error(`check_animation: no Chromium at ${CHROMIUM} (tools/install-deps.sh installs Debian's chromium)`);
  process.exit(2);
}

// The trajectory: time_s and each active joint's angle (columns NAME_rad).
const lines = fs.readFileSync(args.csv, 'utf8').trim().split('\n');
const header = lines[0].split(',');
const rows = lines.slice(1).map((l) => l.split(',').map(Number));
const jointColumns = header.map((h, i) => [h, i]).filter(([h]) => h.endsWith('_rad') && !h.includes('velocity'));

const TYPES = { '.js': 'text/javascript', '.html': 'text/html' };
const server = http.createServer((req, res) => {
  const p = decodeURIComponent(req.url.split('?')[0]);
  const file = p === '/plan.html' ? args.html : null;
  if (!file) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { 'Content-Type': 'text/html' });
  fs.createReadStream(file).pipe(res);
});

let failures = 0;
function check(what, ok, detail = '') {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
  if (!ok) ++failures;
}
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

(async () => {
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const origin = `http://127.0.0.1:${server.address().port}`;
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader'],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 960, height: 720 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
    // unpkg's three and urdf-loader from tools/node_modules (the versions the page names).
    const unpkg = [];
    await page.route('https://unpkg.com/**', (route) => {
      const m = route.request().url().match(/^https:\/\/unpkg\.com\/(three|urdf-loader)@[^/]+\/(.*)$/);
      const file = m && path.normalize(path.join(MODULES, m[1], m[2]));
      if (!file || !file.startsWith(MODULES + path.sep) || !fs.existsSync(file)) return route.abort();
      unpkg.push(m[1]);
      return route.fulfill({ body: fs.readFileSync(file), contentType: TYPES[path.extname(file)] || 'text/javascript' });
    });
    await page.goto(`${origin}/plan.html`);
    await page.waitForFunction(() => window.swzAnimation && window.swzAnimation.ready, null, { timeout: 30000 });
    check('the page loaded three.js and urdf-loader (the versions it names)',
          unpkg.includes('three') && unpkg.includes('urdf-loader'));
    const duration = await page.evaluate(() => window.swzAnimation.duration_s);
    const last = rows[rows.length - 1];
    check('the animation lasts as long as the trajectory', Math.abs(duration - last[0]) < 1e-9,
          `${duration} s against ${last[0]} s`);
    const picks = [0, Math.floor(rows.length / 3), Math.floor((2 * rows.length) / 3), rows.length - 1];
    const seen = [];
    for (const k of picks) {
      const t = rows[k][0];
      const state = await page.evaluate((time) => {
        const a = window.swzAnimation;
        a.setTime(time);
        const joints = {};
        for (const [name, j] of Object.entries(a.robot.joints)) joints[name] = j.angle;
        const frames = {};
        for (const [name, link] of Object.entries(a.robot.links)) {
          link.updateMatrixWorld(true);
          const e = link.matrixWorld.elements;
          frames[name] = [e[12], e[13], e[14]];
        }
        return { joints, frames };
      }, t);
      let worst = 0;
      for (const [column, i] of jointColumns) {
        const name = column.slice(0, -'_rad'.length);
        const value = state.joints[name];
        worst = Math.max(worst, value === undefined ? Infinity : Math.abs(value - rows[k][i]));
      }
      check(`t = ${t.toFixed(2)} s: the ${jointColumns.length} active joints at the trajectory's values`, worst < 1e-6,
            `largest difference ${worst.toExponential(2)} rad`);
      let gap = 0;
      for (let i = 1; i <= 3; ++i) {
        const ball = state.frames[`leg${i}_ball`], socket = state.frames[`platform_socket${i}`];
        gap = Math.max(gap, ball && socket ? dist(ball, socket) : Infinity);
      }
      check(`t = ${t.toFixed(2)} s: assembled, every ball frame on its socket frame`, gap < 1e-6,
            `largest gap ${gap.toExponential(2)} m`);
      seen.push(jointColumns.map(([column]) => state.joints[column.slice(0, -'_rad'.length)]));
    }
    const moved = Math.max(...seen[0].map((v, j) => Math.abs(v - seen[seen.length - 1][j])));
    check('the joints move along the path', moved > 1e-3, `largest change ${moved.toFixed(4)} rad`);
    if (args.png) {
      await page.evaluate((time) => window.swzAnimation.setTime(time), rows[Math.floor(rows.length / 2)][0]);
      await page.screenshot({ path: args.png });
      console.log(`     wrote ${args.png}`);
    }
    check('no error in the page', errors.length === 0, errors.slice(0, 2).join('; '));
  } finally {
    await browser.close();
    server.close();
  }
  process.exit(failures ? 1 : 0);
})().catch((e) => {
  console.error(`check_animation: ${e.stack || e}`);
  process.exit(1);
});
