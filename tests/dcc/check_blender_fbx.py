#!/usr/bin/env python3
"""The reverse direction: Blender imports each file and writes it as FBX with its own exporter (zlib
arrays, its axis conventions, an armature root); mien-cli reads that FBX and must report what Blender
had: the same vertices (control points) and polygons per mesh, shape keys by name, and bones.

Usage: check_blender_fbx.py BLENDER MIEN_CLI FILE..."""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_blender import HERE, blender_env  # noqa: E402


def main():
    blender, cli, files = sys.argv[1], sys.argv[2], sys.argv[3:]
    failures = []
    for path in files:
        name = os.path.basename(path)
        with tempfile.TemporaryDirectory() as tmp:
            dump, fbx = os.path.join(tmp, "dump.json"), os.path.join(tmp, "blender.fbx")
            run = subprocess.run([blender, "-b", "--factory-startup", "--python", os.path.join(HERE, "blender_dump.py"), "--", path, dump, fbx],
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600, env=blender_env())
            if run.returncode != 0 or not os.path.exists(fbx):
                failures.append("%s: Blender failed to export FBX:\n%s" % (name, run.stdout[-3000:]))
                continue
            blender_has = json.load(open(dump))
            info = subprocess.run([cli, "info", "--json", fbx], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
            if info.returncode != 0:
                failures.append("%s: mien-cli cannot read Blender's FBX: %s" % (name, info.stderr.strip()))
                continue
            mien_has = {m["name"]: m for m in json.loads(info.stdout)["meshes"]}
            for mesh, b in blender_has["meshes"].items():
                m = mien_has.get(b["object"])  # FBX models carry Blender's object names
                if m is None:
                    failures.append("%s: Mien has no mesh '%s' (has %s)" % (name, b["object"], list(mien_has)))
                    continue
                for key, mkey in (("vertices", "vertices"), ("polygons", "faces"), ("shapeKeys", "morphTargets")):
                    if m[mkey] != b[key]:
                        failures.append("%s: mesh '%s' %s: Blender %s, Mien %s" % (name, mesh, key, b[key], m[mkey]))
            bones = len(json.loads(info.stdout)["bones"])
            if bones != blender_has["bones"]:
                failures.append("%s: bones: Blender %d, Mien %d" % (name, blender_has["bones"], bones))
            print("%s: Blender's FBX read back, %d meshes" % (name, len(blender_has["meshes"])))
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
