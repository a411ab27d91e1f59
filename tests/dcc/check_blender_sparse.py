#!/usr/bin/env python3
"""Opens glTF files whose morph targets are sparse accessors and the same scenes written dense
(mien-cli transfer --dense-morphs) in Blender headless, and checks that Blender's importer gives every
mesh the same shape keys with the same vertex positions in both, within 1e-5 of the mesh's size, and
that the sparse file is the smaller. Prints both sizes. Exits 1 on any difference.

Usage: check_blender_sparse.py BLENDER SPARSE.glb DENSE.glb [SPARSE2.glb DENSE2.glb ...]"""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_blender import blender_env  # noqa: E402

DUMP = r'''
import bpy, json, sys
import numpy as np
np.bool = bool  # Debian's Blender 3.4 importer still names numpy's removed alias
path, out = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
meshes = {}
for o in bpy.data.objects:
    if o.type != "MESH" or not o.data.shape_keys:
        continue
    keys = {}
    for kb in o.data.shape_keys.key_blocks:
        keys[kb.name] = [c for p in kb.data for c in p.co]
    meshes[o.data.name] = keys
json.dump(meshes, open(out, "w"))
'''


def dump(blender, script, path, out):
    run = subprocess.run([blender, "-b", "--factory-startup", "--python", script, "--", path, out], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, timeout=600, env=blender_env())
    if run.returncode != 0 or not os.path.exists(out):
        sys.exit("%s: Blender failed to import:\n%s" % (os.path.basename(path), run.stdout[-3000:]))
    return json.load(open(out))


def compare(blender, sparse, dense):
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "dump.py")
        open(script, "w").write(DUMP)
        a = dump(blender, script, sparse, os.path.join(tmp, "sparse.json"))
        b = dump(blender, script, dense, os.path.join(tmp, "dense.json"))
    failures = []
    if not a:
        failures.append("no mesh with shape keys in %s" % sparse)
    if sorted(a) != sorted(b):
        failures.append("meshes differ: %s against %s" % (sorted(a), sorted(b)))
    keys = 0
    for mesh in sorted(set(a) & set(b)):
        if sorted(a[mesh]) != sorted(b[mesh]):
            failures.append("mesh '%s': shape keys %s against %s" % (mesh, sorted(a[mesh]), sorted(b[mesh])))
            continue
        basis = b[mesh][next(iter(b[mesh]))]
        size = max(max(basis[i::3]) - min(basis[i::3]) for i in range(3))
        for key in sorted(a[mesh]):
            p, q = a[mesh][key], b[mesh][key]
            worst = max((abs(x - y) for x, y in zip(p, q)), default=0.0)
            if len(p) != len(q) or worst > 1e-5 * size:
                failures.append("mesh '%s' key '%s': %d against %d coordinates, largest difference %g (size %g)" %
                                (mesh, key, len(p), len(q), worst, size))
            keys += 1
    small, large = os.path.getsize(sparse), os.path.getsize(dense)
    if small >= large:
        failures.append("%s is %d bytes, not smaller than the dense file's %d" % (sparse, small, large))
    print("%s: %d shape keys as in the dense file; %d bytes against %d dense (%.2f times smaller)" %
          (os.path.basename(sparse), keys, small, large, large / max(1, small)))
    return failures


def main():
    blender, files = sys.argv[1], sys.argv[2:]
    if not files or len(files) % 2:
        sys.exit(__doc__)
    failures = []
    for k in range(0, len(files), 2):
        failures += compare(blender, files[k], files[k + 1])
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
