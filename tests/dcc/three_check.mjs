// Loads GLB files in three.js (GLTFLoader) inside headless Chromium, as a web viewer would, and checks
// what the page got against what `mien-cli info --json` says the file holds: every mesh with its morph
// targets by name, skinned meshes with their bones, every animation clip by name and duration, and
// each clip played by an AnimationMixer at fixed times moving what it animates. Fails on any loader,
// page or console error. Usage:
//   node three_check.mjs THREE_DIR CHROMIUM MIEN_CLI FILE.glb...
// THREE_DIR is the npm package `three` (scripts/install-deps --test puts it in .tools/node_modules).
import { createServer } from 'node:http';
import { readFileSync, existsSync, rmSync } from 'node:fs';
import { execFileSync, spawn } from 'node:child_process';
import path from 'node:path';

const [threeDir, chromium, cli, ...files] = process.argv.slice(2);
if (!threeDir || !chromium || !cli || files.length === 0) {
  console.error('usage: node three_check.mjs THREE_DIR CHROMIUM MIEN_CLI FILE.glb...');
  process.exit(2);
}
if (!existsSync(path.join(threeDir, 'build', 'three.module.js'))) {
  console.error(`three.js not found in ${threeDir} (scripts/install-deps --test installs it)`);
  process.exit(2);
}

// The page: loads each file, reports what three.js made of it, and plays every clip.
const page = `<!doctype html><meta charset="utf-8">
<script type="importmap">{"imports": {"three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const errors = [];
window.addEventListener('error', (e) => errors.push('page: ' + e.message));
window.addEventListener('unhandledrejection', (e) => errors.push('promise: ' + (e.reason && e.reason.message || e.reason)));
const consoleError = console.error, consoleWarn = console.warn;
console.error = (...a) => { errors.push('console.error: ' + a.join(' ')); consoleError(...a); };
console.warn = (...a) => { errors.push('console.warn: ' + a.join(' ')); consoleWarn(...a); };
const files = ${JSON.stringify(files.map((f, i) => `/file/${i}`))};
const results = [];
for (const url of files) {
  const r = { url, meshes: {}, bones: 0, clips: [], errors: [] };
  try {
    const gltf = await new GLTFLoader().loadAsync(url);
    const bones = new Set();
    gltf.scene.traverse((o) => {
      if (o.isMesh) {
        const entry = r.meshes[o.name] = r.meshes[o.name] || { morphs: [], skinned: false, vertices: 0 };
        entry.morphs = Object.keys(o.morphTargetDictionary || {});
        // Each target's offsets summed (|x| + |y| + |z| over its vertices): sparse and dense files compare.
        entry.sums = (o.geometry.morphAttributes.position || []).map((a) => {
          let sum = 0;
          for (let k = 0; k < a.count * 3; ++k) sum += Math.abs(a.array[k]);
          return sum;
        });
        entry.influences = (o.morphTargetInfluences || []).length;
        entry.vertices += o.geometry.attributes.position.count;
        entry.skinned = entry.skinned || !!o.isSkinnedMesh;
        if (o.isSkinnedMesh) for (const b of o.skeleton.bones) bones.add(b.name);
      }
    });
    r.bones = bones.size;
    const mixer = new THREE.AnimationMixer(gltf.scene);
    for (const clip of gltf.animations) {
      const c = { name: clip.name, duration: clip.duration, tracks: clip.tracks.length, moved: 0 };
      const action = mixer.clipAction(clip);
      action.play();
      // The state at fixed times: each morph influence and bone rotation it sets, and whether any changed.
      let first = null;
      for (const t of [0, 0.13, 0.37, 0.61, 0.89].map((f) => f * clip.duration)) {  // off the clips' key grid
        mixer.setTime(t);
        const state = [];
        gltf.scene.traverse((o) => {
          if (o.morphTargetInfluences) state.push(...o.morphTargetInfluences);
          if (o.isBone) state.push(o.quaternion.x, o.quaternion.y, o.quaternion.z, o.quaternion.w, o.position.x, o.position.y, o.position.z);
        });
        if (first === null) first = state;
        else c.moved = Math.max(c.moved, ...state.map((v, i) => Math.abs(v - first[i])));
      }
      action.stop();
      r.clips.push(c);
    }
  } catch (e) {
    r.errors.push('load: ' + (e && e.message || e));
  }
  results.push(r);
}
await fetch('/result', { method: 'POST', body: JSON.stringify({ results, errors }) });
</script>`;

const server = createServer((req, res) => {
  const url = decodeURIComponent(req.url.split('?')[0]);
  const send = (code, type, body) => { res.writeHead(code, { 'Content-Type': type }); res.end(body); };
  if (req.method === 'POST' && url === '/result') {
    let body = '';
    req.on('data', (d) => { body += d; });
    req.on('end', () => { send(200, 'text/plain', 'ok'); finish(JSON.parse(body)); });
    return;
  }
  if (url === '/' || url === '/index.html') return send(200, 'text/html', page);
  if (url.startsWith('/file/')) {
    const f = files[Number(url.slice(6))];
    return f ? send(200, 'model/gltf-binary', readFileSync(f)) : send(404, 'text/plain', 'no such file');
  }
  if (url.startsWith('/three/')) {
    const p = path.join(threeDir, path.normalize(url.slice(7)));
    if (p.startsWith(threeDir) && existsSync(p)) return send(200, 'text/javascript', readFileSync(p));
  }
  send(404, 'text/plain', 'not found');
});

let browser = null;
const profile = path.join(process.env.TMPDIR || '/tmp', `mien-three-${process.pid}`);  // Chromium's, removed at the end
process.on('exit', () => rmSync(profile, { recursive: true, force: true }));
const timer = setTimeout(() => { console.error('FAIL: the page did not report within 300 s'); browser && browser.kill(); process.exit(1); }, 300000);

function finish({ results, errors }) {
  clearTimeout(timer);
  browser.kill();
  server.close();
  const failures = errors.slice();
  results.forEach((r, i) => {
    const file = path.basename(files[i]);
    const renamed = new Set();
    failures.push(...r.errors.map((e) => `${file}: ${e}`));
    let info;
    try {
      info = JSON.parse(execFileSync(cli, ['info', '--json', files[i]], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }));
    } catch (e) {
      failures.push(`${file}: mien-cli info cannot read it: ${String(e.stderr || e.message).trim()}`);
      return;
    }
    for (const m of info.meshes) {
      // three.js makes node names unique: a mesh named as a bone ("head") becomes "head_1".
      const key = Object.keys(r.meshes).find((k) => k === m.name || k.replace(/_\d+$/, '') === m.name);
      const got = key && r.meshes[key];
      if (!got) { failures.push(`${file}: mesh '${m.name}' missing in three.js (got ${Object.keys(r.meshes)})`); continue; }
      if (key !== m.name) renamed.add(`${m.name} -> ${key}`);
      const want = [...m.morphTargets].sort(), have = [...got.morphs].sort();
      if (JSON.stringify(want) !== JSON.stringify(have))
        failures.push(`${file}: mesh '${m.name}' morph targets ${JSON.stringify(have)}, the file has ${JSON.stringify(want)}`);
      if (got.influences !== m.morphTargets.length)
        failures.push(`${file}: mesh '${m.name}' has ${got.influences} morph influences for ${m.morphTargets.length} targets`);
      if (m.skinned && !got.skinned) failures.push(`${file}: mesh '${m.name}' is skinned in the file, not in three.js`);
    }
    if (info.meshes.some((m) => m.skinned) && r.bones === 0) failures.push(`${file}: no bones in three.js`);
    const clips = new Map(r.clips.map((c) => [c.name, c]));
    for (const a of info.animations) {
      const c = clips.get(a.name);
      if (!c) { failures.push(`${file}: clip '${a.name}' missing in three.js`); continue; }
      if (Math.abs(c.duration - a.duration) > 1e-3) failures.push(`${file}: clip '${a.name}' lasts ${c.duration} s, the file ${a.duration} s`);
      if (!(c.moved > 1e-4)) failures.push(`${file}: clip '${a.name}' moves nothing when played`);
    }
    console.log(`${file}: ${Object.keys(r.meshes).length} meshes, ` +
      `${Object.values(r.meshes).reduce((n, m) => n + m.morphs.length, 0)} morph targets, ${r.bones} bones, ` +
      `${r.clips.length} clips (${r.clips.map((c) => `${c.name} ${c.duration.toFixed(2)} s`).join(', ')})` +
      (renamed.size ? `; renamed by three.js: ${[...renamed].join(', ')}` : ''));
  });
  // A file named *_sparse.glb next to its *_dense.glb: three.js reads the same offsets from both (to
  // 1e-3 of their sum: the sparse file leaves out offsets under 1e-6 of the diagonal, which on ICT's
  // transfer add up to 1.4e-4 of it; a misread sparse accessor is off by far more).
  files.forEach((f, i) => {
    const j = files.indexOf(f.replace(/_sparse\.glb$/, '_dense.glb'));
    if (!f.endsWith('_sparse.glb') || j < 0) return;
    for (const [name, m] of Object.entries(results[i].meshes)) {
      const d = results[j].meshes[name];
      const worst = Math.max(0, ...m.sums.map((v, k) => Math.abs(v - ((d && d.sums[k]) ?? Infinity)) / Math.max(1e-12, Math.abs(v))));
      if (!(worst <= 1e-3)) failures.push(`${path.basename(f)}: mesh '${name}' morph offsets differ from the dense file's (${worst})`);
      else console.log(`${path.basename(f)}: mesh '${name}' morph offsets as in ${path.basename(files[j])}`);
    }
  });
  for (const f of failures) console.log('FAIL ' + f);
  process.exit(failures.length ? 1 : 0);
}

server.listen(0, '127.0.0.1', () => {
  const url = `http://127.0.0.1:${server.address().port}/`;
  browser = spawn(chromium, ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--user-data-dir=' + profile, url],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  let log = '';
  browser.stderr.on('data', (d) => { log += d; });
  browser.on('exit', (code) => {
    if (timer._destroyed) return;
    console.error(`FAIL: ${chromium} exited (${code}) before the page reported:\n${log.slice(-2000)}`);
    process.exit(1);
  });
});
