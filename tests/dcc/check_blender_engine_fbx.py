#!/usr/bin/env python3
"""The Unreal and Unity presets' FBX files imported into Blender with the importer options the users of
those engines set when they check a file before sending it on (docs/formats.md, "Presets"), and
compared with what Mien wrote (STEM_info.json, `mien-cli info --json` of the same file):

- upright and to scale: Blender's rest-pose bounds in metres are the file's (centimetres) over 100,
  the head's up along Blender's Z and its face toward Blender's -Y (the file's declared axes read);
- smoothing and normals: every polygon smooth, the file's normals taken as custom normals;
- every shape key by name, every bone, the clip's length;
- no vertex with more bone influences than the preset allows (4 for Unity, 8 for Unreal).

Usage: check_blender_engine_fbx.py BLENDER unreal=FILE.fbx unity=FILE.fbx
Blender runs blender_dump.py with the preset's importer options."""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_blender import HERE, blender_env  # noqa: E402

# Blender's FBX importer options per preset. Both read the file's own axes and unit (manual
# orientation off; the importer always applies the unit) and its normals as custom normals, with the animation.
# Unreal users keep the bones as the file has them (no automatic orientation, Y primary axis: the
# skeleton goes back to the engine unchanged); Unity users let Blender orient the bones for display.
IMPORT_OPTIONS = {
    "unreal": dict(use_custom_normals=True, use_anim=True, use_manual_orientation=False, global_scale=1.0,
                   automatic_bone_orientation=False, primary_bone_axis="Y", secondary_bone_axis="X", force_connect_children=False,
                   ignore_leaf_bones=False, use_prepost_rot=True),
    "unity": dict(use_custom_normals=True, use_anim=True, use_manual_orientation=False, global_scale=1.0,
                  automatic_bone_orientation=True, ignore_leaf_bones=False),
}
MAX_INFLUENCES = {"unreal": 8, "unity": 4}


def check(blender, preset, path):
    name = os.path.basename(path)
    info = json.load(open(os.path.splitext(path)[0] + "_info.json"))
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "dump.json")
        run = subprocess.run([blender, "-b", "--factory-startup", "--python", os.path.join(HERE, "blender_dump.py"), "--",
                              "--fbx-options", json.dumps(IMPORT_OPTIONS[preset]), path, out],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600, env=blender_env())
        if run.returncode != 0 or not os.path.exists(out):
            return ["%s: Blender failed to import it with the %s options:\n%s" % (name, preset, run.stdout[-3000:])]
        got = json.load(open(out))
    failures = []
    # Mien's info reads the declared axes back to Y up, +Z front, in the file's centimetres.
    lo, hi = info["bounds"]["min"], info["bounds"]["max"]
    want_lo = [lo[0] / 100, -hi[2] / 100, lo[1] / 100]  # Blender: X right, -Y front, Z up, metres
    want_hi = [hi[0] / 100, -lo[2] / 100, hi[1] / 100]
    tol = 0.005 * info["bounds"]["diagonal"] / 100
    meshes = got["meshes"]
    if not meshes:
        failures.append("%s: Blender imported no mesh" % name)
    have_lo = [min(m["min"][k] for m in meshes.values()) for k in range(3)] if meshes else want_lo
    have_hi = [max(m["max"][k] for m in meshes.values()) for k in range(3)] if meshes else want_hi
    for k, axis in enumerate("XYZ"):
        if abs(have_lo[k] - want_lo[k]) > tol or abs(have_hi[k] - want_hi[k]) > tol:
            failures.append("%s: Blender's %s extent %.4f..%.4f m, the file's %.4f..%.4f m (up Z, front -Y, cm / 100)"
                            % (name, axis, have_lo[k], have_hi[k], want_lo[k], want_hi[k]))
    for m in info["meshes"]:
        g = meshes.get(m["name"])
        if g is None:
            failures.append("%s: Blender has no mesh '%s' (has %s)" % (name, m["name"], list(meshes)))
            continue
        if not g["smooth"]:
            failures.append("%s: mesh '%s' has flat polygons (smoothing not read)" % (name, m["name"]))
        if not g["customNormals"]:
            failures.append("%s: mesh '%s': the file's normals were not imported as custom normals" % (name, m["name"]))
        if g["shapeKeys"] != m["morphTargets"]:
            failures.append("%s: mesh '%s' shape keys: file %s, Blender %s" % (name, m["name"], m["morphTargets"], g["shapeKeys"]))
        if g["maxInfluences"] > MAX_INFLUENCES[preset]:
            failures.append("%s: mesh '%s' has a vertex with %d bone influences, the %s preset allows %d"
                            % (name, m["name"], g["maxInfluences"], preset, MAX_INFLUENCES[preset]))
    if got["bones"] != len(info["bones"]):
        failures.append("%s: bones: file %d, Blender %d" % (name, len(info["bones"]), got["bones"]))
    duration = max([a["duration"] for a in info["animations"]] or [0.0])
    if duration > 0:
        if not got["actions"]:
            failures.append("%s: Blender imported no animation" % name)
        else:
            span = max(a["frameRange"][1] for a in got["actions"]) - min(a["frameRange"][0] for a in got["actions"])
            if abs(span - duration * got["fps"]) > 1.01:
                failures.append("%s: the clip spans %.1f frames in Blender, %.1f in the file" % (name, span, duration * got["fps"]))
    print("%s (%s options): %d meshes, %d bones, %d actions, extent %s m" % (
        name, preset, len(meshes), got["bones"], len(got["actions"]), ["%.3f" % (b - a) for a, b in zip(have_lo, have_hi)]))
    return failures


def main():
    blender, pairs = sys.argv[1], sys.argv[2:]
    failures = []
    for pair in pairs:
        preset, _, path = pair.partition("=")
        if preset not in IMPORT_OPTIONS or not path:
            print("usage: check_blender_engine_fbx.py BLENDER unreal=FILE.fbx unity=FILE.fbx", file=sys.stderr)
            return 2
        failures += check(blender, preset, path)
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
