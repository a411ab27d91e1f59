#!/usr/bin/env python3
"""Every GLB imported by a real engine: Godot 3's glTF importer (Debian's godot3-server, headless).

Usage: check_godot.py GODOT MIEN_CLI FILE.glb...

The files are copied into a new Godot project, imported by the editor (`--editor --quit`), and each
imported scene is instanced by godot_dump.gd, which prints its meshes' blend shapes, its skeletons'
bones and its clips, and plays each clip. Fails unless every file was imported, every mesh with blend
shapes that Mien reads (mien-cli info) has them in Godot by name and in order, the bones are Mien's
(by name, as Godot 3 writes them in lower case, where the file uses engine names, else by count), and every clip is there with its length and
moves a shape or a bone as it plays."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

godot, cli, files = sys.argv[1], sys.argv[2], sys.argv[3:]
here = os.path.dirname(os.path.abspath(__file__))
failures = []
with tempfile.TemporaryDirectory() as project:
    with open(os.path.join(project, "project.godot"), "w") as f:
        f.write('config_version=4\n[application]\nconfig/name="mien-check"\n')
    shutil.copy(os.path.join(here, "godot_dump.gd"), project)
    names = []
    for i, path in enumerate(files):
        name = "f%02d_%s" % (i, os.path.basename(path))
        shutil.copy(path, os.path.join(project, name))
        # Materials, meshes and clips kept inside the imported scene: an import that writes .material
        # files beside it starts another scan, and the headless editor then never quits.
        with open(os.path.join(project, name + ".import"), "w") as f:
            f.write('[remap]\n\nimporter="scene"\ntype="PackedScene"\n\n[params]\n\nmaterials/location=1\n'
                    'materials/storage=0\n')
        names.append(name)
    env = dict(os.environ, HOME=project, XDG_DATA_HOME=project, XDG_CONFIG_HOME=project, XDG_CACHE_HOME=project)
    imported = subprocess.run([godot, "--path", project, "--editor", "--quit"], capture_output=True, text=True,
                              timeout=600, env=env)
    # Godot prints an error on one line and where it was raised on the next: any raised by the glTF
    # importer fails the check.
    lines = (imported.stdout + imported.stderr).splitlines()
    for said, where in zip(lines, lines[1:] + [""]):
        if said.startswith(("ERROR", "WARNING")) and ("gltf" in said.lower() or "gltf" in where.lower()):
            failures.append("import: %s (%s)" % (said.strip(), where.strip()))
    dumped = subprocess.run([godot, "--path", project, "-s", "godot_dump.gd", "--"] + names, capture_output=True,
                            text=True, timeout=600, env=env)
    lines = [l for l in dumped.stdout.splitlines() if l.startswith("MIEN_JSON ")]
    if not lines:
        sys.exit("godot printed nothing to check:\n" + dumped.stdout[-2000:] + dumped.stderr[-2000:])
    seen = json.loads(lines[0][len("MIEN_JSON "):])

for path, name in zip(files, names):
    got = seen.get(name, {"error": "not loaded"})
    label = os.path.basename(path)
    if "error" in got:
        failures.append("%s: %s" % (label, got["error"]))
        continue
    info = json.loads(subprocess.run([cli, "info", "--json", path], capture_output=True, text=True, check=True).stdout)
    godot_shapes = [m["shapes"] for m in got["meshes"]]
    for m in info["meshes"]:
        if m["morphTargets"] and m["morphTargets"] not in godot_shapes:
            failures.append("%s: mesh %s: its %d blend shapes are not in Godot (%s)" %
                            (label, m["name"], len(m["morphTargets"]), godot_shapes))
    bones = [b for s in got["skeletons"] for b in s]
    engine_names = all(c.isalnum() or c in "_-" for b in info["bones"] for c in b) and \
        not set(info["bones"]) & {m["name"] for m in info["meshes"]}
    # Godot 3 writes bone names in lower case with underscores between words (eye_L -> eye_l).
    def folded(names):
        return sorted(n.lower().replace("_", "") for n in names)
    if engine_names and folded(bones) != folded(info["bones"]):
        failures.append("%s: bones %s in Godot, %s in the file" % (label, bones, info["bones"]))
    elif len(bones) != len(info["bones"]):
        failures.append("%s: %d bones in Godot, %d in the file" % (label, len(bones), len(info["bones"])))
    clips = {a["name"]: a for a in got["animations"]}
    for a in info["animations"]:
        g = clips.get(a["name"])
        if g is None:
            failures.append("%s: clip %s is missing in Godot (%s)" % (label, a["name"], sorted(clips)))
        elif abs(g["length"] - a["duration"]) > 1e-3 or g["tracks"] == 0 or not g["moved"] > 0:
            failures.append("%s: clip %s: %.3f s and %d tracks in Godot (%.3f s in the file), moved %g" %
                            (label, a["name"], g["length"], g["tracks"], a["duration"], g["moved"]))
    print("%s: %d meshes, %d blend shapes, %d bones, %d clips in Godot" %
          (label, len(got["meshes"]), sum(len(s) for s in godot_shapes), len(bones), len(got["animations"])))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("godot: %d files imported with every blend shape, bone and clip" % len(files))
