#!/usr/bin/env python3
"""Imports each glTF/GLB file into Blender headless and compares what Blender built with what the file
holds, read independently here: vertices, polygons, bones, vertex groups and their weight sums, shape
keys with their names, the animation frame range. Exits 1 on any difference.

Usage: check_blender.py BLENDER FILE...
An FBX file is compared with STEM_info.json beside it: the report of the scene it was written from."""
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
COMPONENT = {5120: ("b", 1), 5121: ("B", 1), 5122: ("h", 2), 5123: ("H", 2), 5125: ("I", 4), 5126: ("f", 4)}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def load_gltf(path):
    data = open(path, "rb").read()
    if data[:4] == b"glTF":
        length = struct.unpack_from("<I", data, 12)[0]
        doc = json.loads(data[20:20 + length])
        binary = data[20 + length + 8:]
        buffers = [binary]
    else:
        import base64
        doc = json.loads(data)
        buffers = [base64.b64decode(b["uri"].split(",", 1)[1]) for b in doc.get("buffers", [])]
    return doc, buffers


def accessor(doc, buffers, index):
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    fmt, size = COMPONENT[a["componentType"]]
    n = WIDTH[a["type"]]
    stride = view.get("byteStride", size * n)
    base = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    buf = buffers[view["buffer"]]
    return [struct.unpack_from("<" + fmt * n, buf, base + i * stride) for i in range(a["count"])]


def expected(path):
    doc, buffers = load_gltf(path)
    meshes = {}
    joint_names = {}
    for skin in doc.get("skins", []):
        for k, j in enumerate(skin["joints"]):
            joint_names[k] = doc["nodes"][j].get("name", "joint%d" % j)
    for mesh in doc.get("meshes", []):
        verts = polys = 0
        sums = {}
        for prim in mesh["primitives"]:
            count = doc["accessors"][prim["attributes"]["POSITION"]]["count"]
            verts += count
            polys += (doc["accessors"][prim["indices"]]["count"] if "indices" in prim else count) // 3
            if "JOINTS_0" in prim:
                for js, ws in zip(accessor(doc, buffers, prim["attributes"]["JOINTS_0"]),
                                  accessor(doc, buffers, prim["attributes"]["WEIGHTS_0"])):
                    for j, w in zip(js, ws):
                        if w > 0:
                            name = joint_names[j]
                            sums[name] = sums.get(name, 0.0) + w
        meshes[mesh.get("name", "")] = {
            "vertices": verts,
            "polygons": polys,
            "shapeKeys": mesh.get("extras", {}).get("targetNames", []),
            "vertexGroups": sums,
        }
    bones = sum(len(s["joints"]) for s in doc.get("skins", []))
    end = 0.0
    for anim in doc.get("animations", []):
        for smp in anim["samplers"]:
            end = max(end, doc["accessors"][smp["input"]]["max"][0])
    return {"meshes": meshes, "bones": bones, "duration": end, "animated": bool(doc.get("animations"))}


def blender_env():
    # Blender's embedded Python finds its standard library from the python3 on PATH; a Python from a
    # version manager (pyenv) earlier on PATH hides Debian's and with it Debian's numpy.
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYENV") and k != "PYTHONPATH" and k != "PYTHONHOME"}
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep) if ".pyenv" not in p)
    return env


def expected_from_info(path):
    """For an FBX file: what Mien wrote it from, as `mien-cli info --json` printed it (STEM_info.json, as mien-cli demo writes it)."""
    info = json.load(open(os.path.splitext(path)[0] + "_info.json"))
    meshes = {}
    for m in info["meshes"]:
        meshes[m["name"]] = {"vertices": m["vertices"], "polygons": m["faces"], "shapeKeys": m["morphTargets"],
                             "vertexGroups": m.get("weightSums", {})}
    duration = max([a["duration"] for a in info["animations"]] or [0.0])
    return {"meshes": meshes, "bones": len(info["bones"]), "duration": duration, "animated": bool(info["animations"])}


def main():
    blender, files = sys.argv[1], sys.argv[2:]
    failures = []
    for path in files:
        want = expected_from_info(path) if path.lower().endswith(".fbx") else expected(path)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "dump.json")
            run = subprocess.run([blender, "-b", "--factory-startup", "--python", os.path.join(HERE, "blender_dump.py"), "--", path, out],
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600, env=blender_env())
            if run.returncode != 0 or not os.path.exists(out):
                failures.append("%s: Blender failed to import:\n%s" % (path, run.stdout[-3000:]))
                continue
            got = json.load(open(out))
        name = os.path.basename(path)
        for mesh, w in want["meshes"].items():
            g = got["meshes"].get(mesh)
            if g is None:
                failures.append("%s: Blender has no mesh '%s' (has %s)" % (name, mesh, list(got["meshes"])))
                continue
            for key in ("vertices", "polygons", "shapeKeys"):
                if g[key] != w[key]:
                    failures.append("%s: mesh '%s' %s: file %s, Blender %s" % (name, mesh, key, w[key], g[key]))
            if w["vertexGroups"]:
                # Every vertex of a skinned mesh is in a group, and its weights sum to 1.
                if g.get("ungrouped", 0):
                    failures.append("%s: mesh '%s': %d vertices in no vertex group" % (name, mesh, g["ungrouped"]))
                lo, hi = g.get("weightSumRange", [1.0, 1.0])
                if abs(lo - 1.0) > 1e-3 or abs(hi - 1.0) > 1e-3:
                    failures.append("%s: mesh '%s': per-vertex weight sums from %.4f to %.4f" % (name, mesh, lo, hi))
            for group, total in w["vertexGroups"].items():
                have = g["vertexGroups"].get(group, 0.0)
                if not math.isclose(have, total, rel_tol=1e-4, abs_tol=1e-3):
                    failures.append("%s: mesh '%s' vertex group '%s' weight sum: file %.4f, Blender %.4f" % (name, mesh, group, total, have))
        if got["bones"] != want["bones"]:
            failures.append("%s: bones: file %d, Blender %d" % (name, want["bones"], got["bones"]))
        if want["animated"]:
            if not got["actions"]:
                failures.append("%s: Blender imported no animation" % name)
            else:
                last = max(a["frameRange"][1] for a in got["actions"])
                first = min(a["frameRange"][0] for a in got["actions"])
                frames = want["duration"] * got["fps"]
                if abs((last - first) - frames) > 1.01:
                    failures.append("%s: animation spans %.1f frames in Blender, %.1f in the file" % (name, last - first, frames))
        print("%s: %d meshes, %d bones, %d actions checked" % (name, len(want["meshes"]), got["bones"], len(got["actions"])))
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
