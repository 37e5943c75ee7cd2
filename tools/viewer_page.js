// SPDX-License-Identifier: BSD-3-Clause
// What three.js viewers make of swz's files, run in headless Chromium by tools/check_viewers.js: a URDF
// through urdf-loader (the loader of three.js URDF viewers), a glTF/GLB scene through three's GLTFLoader
// and an OBJ scene through three's OBJLoader, each at its defaults, as a new user opens them. Each check
// returns what the viewer shows: the parts by name with their world bounding boxes (three.js, +Y up), and
// for the URDF its joints and where its ball frames land.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import URDFLoader from 'urdf-loader';

const box = (object) => {
  const b = new THREE.Box3().setFromObject(object, true);
  return { min: b.min.toArray(), max: b.max.toArray() };
};

// A URDF as urdf-loader reads it, with every mesh loaded (package://NAME/ served from /packages/NAME/),
// at all-zero joints and turned +Z up to +Y up as urdf-loader's examples do (robot.rotation.x = -pi / 2),
// in a scene of its own; `errors` lists what could not be loaded.
async function loadUrdf(url) {
  const manager = new THREE.LoadingManager();
  const loader = new URDFLoader(manager);
  loader.packages = (name) => `${location.origin}/packages/${name}`;
  const errors = [];
  const loaded = new Promise((resolve) => { manager.onLoad = resolve; });
  manager.onError = (item) => errors.push(`cannot load ${item}`);
  const robot = await new Promise((resolve, reject) => loader.load(url, resolve, undefined, reject));
  await loaded;
  robot.rotation.x = -Math.PI / 2;
  const scene = new THREE.Scene();
  scene.add(robot);
  scene.updateMatrixWorld(true);
  return { robot, scene, errors };
}

// What a URDF viewer shows first. Visuals are named link#k: the k-th visual of the link.
window.checkUrdf = async (url) => {
  const { robot, errors } = await loadUrdf(url);
  const joints = {};
  for (const [name, joint] of Object.entries(robot.joints)) {
    joints[name] = { type: joint.jointType, value: Array.from(joint.jointValue) };
  }
  const frames = {};
  for (const [name, link] of Object.entries(robot.links)) {
    frames[name] = new THREE.Vector3().setFromMatrixPosition(link.matrixWorld).toArray();
  }
  const parts = {};
  for (const [name, link] of Object.entries(robot.links)) {
    link.children.filter((c) => c.isURDFVisual).forEach((visual, k) => {
      let meshes = 0;
      visual.traverse((o) => { if (o.isMesh) ++meshes; });
      parts[`${name}#${k}`] = { ...box(visual), meshes };
    });
  }
  return { errors, joints, frames, parts, robot: box(robot) };
};

// The parts of a scene file: every mesh by its own name, or its node's when it has none.
function sceneParts(root) {
  root.updateMatrixWorld(true);
  const parts = {};
  root.traverse((o) => {
    if (!o.isMesh) return;
    const name = o.name || (o.parent && o.parent.name) || '';
    parts[name] = { ...box(o), extras: o.userData || {} };
  });
  return { parts, all: box(root) };
}

window.checkGltf = async (url) => {
  const gltf = await new GLTFLoader().loadAsync(url);
  const nodes = [];
  gltf.scene.traverse((o) => nodes.push({ name: o.name, extras: o.userData, mesh: !!o.isMesh }));
  return { ...sceneParts(gltf.scene), nodes };
};

window.checkObj = async (url) => sceneParts(await new OBJLoader().loadAsync(url));

// A picture of a URDF as a viewer shows it at all-zero joints (WebGL, Chromium's software renderer).
window.renderUrdf = async (url, width, height) => {
  const { scene } = await loadUrdf(url);
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.5));
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(2, 4, 3);
  scene.add(sun);
  const grid = new THREE.GridHelper(2.4, 12, 0x888888, 0xcccccc);
  grid.position.y = -0.21;
  scene.add(grid);
  const camera = new THREE.PerspectiveCamera(35, width / height, 0.05, 20);
  camera.position.set(2.1, 1.5, 2.4);
  camera.lookAt(0, 0.35, 0);
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setSize(width, height);
  document.body.appendChild(renderer.domElement);
  renderer.render(scene, camera);
  return renderer.domElement.toDataURL('image/png');
};
