// Silhouettes of a GLB as three.js draws it, for the comparison with Mien's viewport
// (compare_frames.py): GLTFLoader in headless Chromium (WebGL through SwiftShader), the first clip
// played to each time, every mesh white on black, seen with the camera of Mien's viewport
// (widgets/viewport/camera.cpp: 35 degrees vertical field of view, looking at the centre of the
// scene's bounds from 1.05 times the distance that fits a sphere of half their diagonal).
// VIEW is front (the camera on +Z) or side (on +X), as the viewport's views.
// Usage: node three_frames.mjs THREE_DIR CHROMIUM FILE.glb VIEW WIDTH HEIGHT CX CY CZ RADIUS OUT_PREFIX T1 [T2 ...]
// writes OUT_PREFIX_<i>.png for the i-th time.
import { createServer } from 'node:http';
import { readFileSync, existsSync, rmSync } from 'node:fs';
import { spawn } from 'node:child_process';
import path from 'node:path';

const [threeDir, chromium, file, view, width, height, cx, cy, cz, radius, prefix, ...times] = process.argv.slice(2);
if (!prefix || times.length === 0 || (view !== 'front' && view !== 'side')) {
  console.error('usage: node three_frames.mjs THREE_DIR CHROMIUM FILE.glb front|side WIDTH HEIGHT CX CY CZ RADIUS OUT_PREFIX T1 [T2 ...]');
  process.exit(2);
}
const [ex, ez] = view === 'side' ? [1, 0] : [0, 1];
const W = Number(width), H = Number(height);
const page = (seconds) => `<!doctype html><meta charset="utf-8"><style>body{margin:0;background:#000}</style>
<script type="importmap">{"imports": {"three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(${W}, ${H});
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x000000);
scene.overrideMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff, side: THREE.DoubleSide });
const gltf = await new GLTFLoader().loadAsync('/file.glb');
scene.add(gltf.scene);
gltf.scene.traverse((o) => { if (o.isMesh) o.frustumCulled = false; });
if (gltf.animations.length) {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(gltf.animations[0]).play();
  mixer.setTime(${Number(seconds)});
}
gltf.scene.updateMatrixWorld(true);
const r = ${Number(radius)}, fov = 35;
const d = r / Math.sin(fov * Math.PI / 360) * 1.05;
const camera = new THREE.PerspectiveCamera(fov, ${W} / ${H}, Math.max(d - 4 * r, d * 0.01), d + 4 * r);
camera.position.set(${Number(cx)} + ${ex} * d, ${Number(cy)}, ${Number(cz)} + ${ez} * d);
camera.lookAt(${Number(cx)}, ${Number(cy)}, ${Number(cz)});
renderer.render(scene, camera);
</script>`;
const profile = path.join(process.env.TMPDIR || '/tmp', `mien-frames-${process.pid}`);  // Chromium's, removed at the end
process.on('exit', () => rmSync(profile, { recursive: true, force: true }));
let current = '';
const server = createServer((req, res) => {
  const url = decodeURIComponent(req.url.split('?')[0]);
  if (url === '/') return res.writeHead(200, { 'Content-Type': 'text/html' }).end(current);
  if (url === '/file.glb') return res.writeHead(200, { 'Content-Type': 'model/gltf-binary' }).end(readFileSync(file));
  if (url.startsWith('/three/')) {
    const p = path.join(threeDir, path.normalize(url.slice(7)));
    if (p.startsWith(threeDir) && existsSync(p)) return res.writeHead(200, { 'Content-Type': 'text/javascript' }).end(readFileSync(p));
  }
  res.writeHead(404).end();
});
const shoot = (i) => new Promise((resolve, reject) => {
  current = page(times[i]);
  const out = path.resolve(`${prefix}_${i}.png`);
  const url = `http://127.0.0.1:${server.address().port}/`;
  const browser = spawn(chromium, ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--hide-scrollbars', '--no-first-run', '--user-data-dir=' + profile, `--window-size=${W},${H}`, '--virtual-time-budget=15000', '--screenshot=' + out, url], { stdio: 'ignore' });
  browser.on('exit', (code) => (code === 0 && existsSync(out) ? resolve(out) : reject(new Error(`${chromium} failed (${code})`))));
});
server.listen(0, '127.0.0.1', async () => {
  try {
    for (let i = 0; i < times.length; ++i) console.log(`wrote ${await shoot(i)}`);
    server.close();
    process.exit(0);
  } catch (e) {
    console.error(e.message);
    server.close();
    process.exit(1);
  }
});
