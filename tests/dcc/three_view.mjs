// A picture of a GLB as a web page shows it: three.js (GLTFLoader, WebGL through Chromium's
// SwiftShader) in headless Chromium, the first clip played to a time, the camera framing the scene
// from the front. For the docs' side-by-side pictures (docs/screenshots/README.md). Usage:
//   node three_view.mjs THREE_DIR CHROMIUM FILE.glb SECONDS OUT.png
import { createServer } from 'node:http';
import { readFileSync, existsSync } from 'node:fs';
import { spawn } from 'node:child_process';
import path from 'node:path';

const [threeDir, chromium, file, seconds, out] = process.argv.slice(2);
if (!threeDir || !chromium || !file || seconds === undefined || !out) {
  console.error('usage: node three_view.mjs THREE_DIR CHROMIUM FILE.glb SECONDS OUT.png');
  process.exit(2);
}
const page = `<!doctype html><meta charset="utf-8"><style>body{margin:0}</style>
<script type="importmap">{"imports": {"three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setSize(800, 800);
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x303030);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 2.0);
sun.position.set(1, 1, 2);
scene.add(sun);
const gltf = await new GLTFLoader().loadAsync('/file.glb');
scene.add(gltf.scene);
if (gltf.animations.length) {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(gltf.animations[0]).play();
  mixer.setTime(${Number(seconds)});
}
gltf.scene.updateMatrixWorld(true);
const box = new THREE.Box3().setFromObject(gltf.scene);
const c = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
const camera = new THREE.PerspectiveCamera(30, 1, size / 100, size * 10);
camera.position.set(c.x, c.y, c.z + size * 1.6);
camera.lookAt(c);
renderer.render(scene, camera);
</script>`;
const server = createServer((req, res) => {
  const url = decodeURIComponent(req.url.split('?')[0]);
  if (url === '/') return res.writeHead(200, { 'Content-Type': 'text/html' }).end(page);
  if (url === '/file.glb') return res.writeHead(200, { 'Content-Type': 'model/gltf-binary' }).end(readFileSync(file));
  if (url.startsWith('/three/')) {
    const p = path.join(threeDir, path.normalize(url.slice(7)));
    if (p.startsWith(threeDir) && existsSync(p)) return res.writeHead(200, { 'Content-Type': 'text/javascript' }).end(readFileSync(p));
  }
  res.writeHead(404).end();
});
server.listen(0, '127.0.0.1', () => {
  const url = `http://127.0.0.1:${server.address().port}/`;
  const browser = spawn(chromium, ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--window-size=800,800', '--virtual-time-budget=15000', '--screenshot=' + path.resolve(out), url], { stdio: 'ignore' });
  browser.on('exit', (code) => {
    server.close();
    if (code !== 0 || !existsSync(out)) {
      console.error(`${chromium} failed (${code})`);
      process.exit(1);
    }
    console.log(`wrote ${out}`);
    process.exit(0);
  });
});
