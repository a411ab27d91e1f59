#!/bin/sh
# Files written with each export preset, for the clients' checks: the demo's rig in every preset, the
# transferred heads of make_sparse_files.sh for the web (the ICT one when DIR has it), and every GLB of
# the demo (and the transferred ICT head) for Godot in DIR/godot.
# Usage: make_preset_files.sh MIEN_CLI DIR
set -eu
cli=$1
dir=$2
for preset in web godot blender; do
  "$cli" convert "$dir/sample_rig.glb" "$dir/sample_rig_$preset.glb" --preset $preset
done
for preset in unreal unity; do
  "$cli" convert "$dir/sample_rig.glb" "$dir/sample_rig_$preset.fbx" --preset $preset
done
"$cli" convert "$dir/sample_transferred_dense.glb" "$dir/sample_transferred_web.glb" --preset web
if [ -f "$dir/ict_transferred_dense.glb" ]; then
  "$cli" convert "$dir/ict_transferred_dense.glb" "$dir/ict_transferred_web.glb" --preset web
fi
# What Mien reads from each FBX, for the Blender check (STEM_info.json, as the demo writes it).
for preset in unreal unity; do
  "$cli" info --json "$dir/sample_rig_$preset.fbx" > "$dir/sample_rig_${preset}_info.json"
done
mkdir -p "$dir/godot"
for name in sample_template sample_target sample_target_transferred sample_rig sample_detail sample_tears \
  sample_target_performance ict_transferred_sparse; do
  if [ -f "$dir/$name.glb" ]; then
    "$cli" convert "$dir/$name.glb" "$dir/godot/$name.glb" --preset godot 2>/dev/null
  fi
done
