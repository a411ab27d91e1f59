#!/usr/bin/env python3
"""Opens files holding a captured take (mien-cli animate) in Blender headless and checks that it plays
as captured: the take's action keys every shape key that has a channel of its name at every captured
frame, at the captured times (less the first) and with the captured weights. Exits 1 on any difference.

Usage: check_blender_take.py BLENDER TAKE.csv FILE..."""
import csv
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
np.bool = bool
path, out = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
if path.lower().endswith(".fbx"):
    bpy.ops.import_scene.fbx(filepath=path)
else:
    bpy.ops.import_scene.gltf(filepath=path)
fps = bpy.context.scene.render.fps / bpy.context.scene.render.fps_base
curves = {}
for a in bpy.data.actions:
    if "performance" not in a.name:
        continue
    for fc in a.fcurves:
        if fc.data_path.startswith('key_blocks["'):
            name = fc.data_path.split('"')[1]
            curves[name] = [[k.co[0], k.co[1]] for k in fc.keyframe_points]
json.dump({"fps": fps, "curves": curves}, open(out, "w"))
'''


def main():
    blender, take, files = sys.argv[1], sys.argv[2], sys.argv[3:]
    rows = list(csv.reader(open(take)))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    times = [r[0] - data[0][0] for r in data]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "dump.py")
        open(script, "w").write(DUMP)
        for path in files:
            out = os.path.join(tmp, "take.json")
            run = subprocess.run([blender, "-b", "--factory-startup", "--python", script, "--", path, out], stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, text=True, timeout=600, env=blender_env())
            name = os.path.basename(path)
            if run.returncode != 0 or not os.path.exists(out):
                failures.append("%s: Blender failed to import:\n%s" % (name, run.stdout[-3000:]))
                continue
            got = json.load(open(out))
            os.remove(out)
            fps, curves = got["fps"], got["curves"]
            driven = [c for c in header[1:] if c in curves]
            if len(driven) < 5:
                failures.append("%s: only %d shape keys are keyed by the take (%s)" % (name, len(driven), sorted(curves)))
            first = min((k[0] for c in curves.values() for k in c), default=0.0)
            for channel in driven:
                col = header.index(channel)
                keys = curves[channel]
                if len(keys) != len(data):
                    failures.append("%s: '%s' has %d keys for %d captured frames" % (name, channel, len(keys), len(data)))
                    continue
                for k, (frame, value) in enumerate(keys):
                    if abs((frame - first) / fps - times[k]) > 0.5 / fps or abs(value - data[k][col]) > 1e-3:
                        failures.append("%s: '%s' key %d is (%.3f s, %.4f), captured (%.3f s, %.4f)" %
                                        (name, channel, k, (frame - first) / fps, value, times[k], data[k][col]))
                        break
            print("%s: %d shape keys keyed at %d frames (Blender at %g fps)" % (name, len(driven), len(data), fps))
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
