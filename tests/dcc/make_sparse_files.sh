#!/bin/sh
# The transferred heads of the sparse-morph checks, each written twice: sparse morph targets (the
# default) and dense (--dense-morphs). The sample's from the demo files in DIR; with SHARED_DATA also
# ICT-FaceKit's twelve expressions transferred onto identity 001 (landmarks: DIR/ict_landmarks.json,
# written by scripts/facecap-take). Usage: make_sparse_files.sh MIEN_CLI DIR [SHARED_DATA]
set -eu
cli=$1
dir=$2
for mode in sparse dense; do
  flag=
  [ "$mode" = dense ] && flag=--dense-morphs
  "$cli" transfer --template "$dir/sample_template.glb" --target "$dir/sample_target.obj" \
    --template-landmarks "$dir/sample_template_landmarks.json" --target-landmarks "$dir/sample_target_landmarks.json" \
    --expressions-from "$dir/sample_template.glb" --out "$dir/sample_transferred_$mode.glb" \
    --report "$dir/sample_transferred_${mode}_report.json" $flag
done
[ $# -ge 3 ] || exit 0
data=$3
expressions=$(ls "$data"/ict-facekit/*.obj | grep -v -e generic_neutral_mesh -e '/identity[0-9]*\.obj$')
for mode in sparse dense; do
  flag=
  [ "$mode" = dense ] && flag=--dense-morphs
  # shellcheck disable=SC2086
  "$cli" transfer --template "$data/ict-facekit/generic_neutral_mesh.obj" --target "$data/ict-facekit/identity001.obj" \
    --template-landmarks "$dir/ict_landmarks.json" --target-landmarks "$dir/ict_landmarks.json" \
    --expressions $expressions --out "$dir/ict_transferred_$mode.glb" --report "$dir/ict_transferred_${mode}_report.json" $flag
done
