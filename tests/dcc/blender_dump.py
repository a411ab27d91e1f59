# Runs inside Blender (blender -b --python blender_dump.py -- [--fbx-options JSON] IN OUT.json [EXPORT.fbx]):
# imports a glTF/GLB or FBX file into an empty scene (an FBX with the importer options JSON gives, as
# keyword arguments of bpy.ops.import_scene.fbx) and writes what a rigger would check: per mesh object
# the vertex and polygon counts, shape keys, vertex groups with their weight sums, the most bone
# influences of a vertex, the rest pose's world bounds, whether every polygon is smooth and the
# normals are custom ones; bones; animation frame ranges.
import json
import sys

import numpy as np

np.bool = bool  # Blender 3.4's glTF importer uses np.bool, removed from Debian's numpy 1.24
import bpy  # noqa: E402

from mathutils import Vector  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
fbx_options = {}
if args and args[0] == "--fbx-options":
    fbx_options = json.loads(args[1])
    args = args[2:]
src, dst = args[:2]
export_fbx = args[2] if len(args) > 2 else None  # optional: write what was imported as FBX with Blender's exporter
bpy.ops.wm.read_factory_settings(use_empty=True)
if src.lower().endswith(".fbx"):
    bpy.ops.import_scene.fbx(filepath=src, **fbx_options)
else:
    bpy.ops.import_scene.gltf(filepath=src)

out = {"meshes": {}, "bones": 0, "actions": [], "fps": bpy.context.scene.render.fps}
for obj in bpy.context.scene.objects:
    if obj.type == "ARMATURE":
        out["bones"] += len(obj.data.bones)
    if obj.type != "MESH":
        continue
    me = obj.data
    groups = {g.index: g.name for g in obj.vertex_groups}
    sums = {name: 0.0 for name in groups.values()}
    lone = 0  # skinned meshes: vertices in no group
    per_vertex = []
    influences = 0
    for v in me.vertices:
        total = 0.0
        for g in v.groups:
            sums[groups[g.group]] += g.weight
            total += g.weight
        per_vertex.append(total)
        lone += not v.groups
        influences = max(influences, sum(1 for g in v.groups if g.weight > 0.0))
    world = [obj.matrix_world @ Vector(v.co) for v in me.vertices]
    rng = [min(per_vertex), max(per_vertex)] if per_vertex else [0.0, 0.0]
    keys = [k.name for k in me.shape_keys.key_blocks[1:]] if me.shape_keys else []
    out["meshes"][me.name] = {
        "object": obj.name,
        "vertices": len(me.vertices),
        "polygons": len(me.polygons),
        "shapeKeys": keys,
        "vertexGroups": sums,
        "ungrouped": lone if groups else 0,
        "weightSumRange": rng if groups else [1.0, 1.0],
        "maxInfluences": influences,
        "min": [min(p[k] for p in world) for k in range(3)] if world else [0.0] * 3,
        "max": [max(p[k] for p in world) for k in range(3)] if world else [0.0] * 3,
        "smooth": all(p.use_smooth for p in me.polygons),
        "customNormals": bool(me.has_custom_normals),
    }
for a in bpy.data.actions:
    out["actions"].append({"name": a.name, "frameRange": list(a.frame_range)})
if export_fbx:
    bpy.ops.export_scene.fbx(filepath=export_fbx, add_leaf_bones=False, bake_anim=True)
with open(dst, "w") as f:
    json.dump(out, f, indent=1)
