#!/bin/sh
# Seed corpora for the fuzz targets, written afresh into SEEDS/<target>/: the malformed-input corpus
# (tests/data/bad), the shipped landmark and figure files, the facecap take and the MediaPipe face from
# ../shared/data when there, and files Mien writes itself (the demo's outputs, the sample head in every
# format it exports, two projects, formulas).
# Usage: make_seeds.sh MIEN_CLI SOURCE_DIR SEEDS [SHARED_DATA]
set -eu
cli=$1
src=$2
seeds=$3
data=${4:-$src/../shared/data}
rm -rf "$seeds"
mkdir -p "$seeds"
# The sanitized CLI's own leak report is not what this step checks.
ASAN_OPTIONS=detect_leaks=0 "$cli" demo --out "$seeds/demo" --vertices 2000 > /dev/null 2>&1 ||
  { echo "make_seeds: mien-cli demo failed" >&2; exit 1; }
seed() {  # seed TARGET FILE...
  t=$1
  shift
  mkdir -p "$seeds/$t"
  for f in "$@"; do
    if [ -f "$f" ]; then cp "$f" "$seeds/$t/"; fi
  done
}
seed landmarks "$src"/resources/landmarks/*.json "$src"/tests/data/bad/landmarks/* "$seeds"/demo/*_landmarks.json
seed regions "$seeds/demo/sample_detail_regions.json" "$src"/tests/data/bad/regions/* "$src"/resources/figures/ict_fig*.json
seed tears "$src"/resources/figures/ict_tears_*.json "$src"/tests/data/bad/tears/*
printf '{"tears": [{"kind": "drip", "side": "L", "start": 100}, {"kind": "shed", "side": "R", "start": 200}]}\n' \
  > "$seeds/tears/sample.json"
seed performance "$seeds/demo/sample_performance.csv" "$src"/tests/data/bad/performance/* \
  "$data/facecap/facecap_take001_weights.csv"
mkdir -p "$seeds/formula"
n=0
for f in 'alpha*sin(beta*x+t)*exp(-gamma*y^2)' 'cos(x)*cos(y)*t' 'x^2+y^2<1 ? (1-x^2-y^2)*t : 0' \
  'sqrt(abs(x*y))+min(x,y)' 'atan2(y,x)/_pi' '-ln(1+x^2)*sinh(t)' 'sin(3*x)*tanh(y)' '(x>0)*(y<0)'; do
  printf '%s' "$f" > "$seeds/formula/f$n"
  n=$((n + 1))
done
mkdir -p "$seeds/project"
cp "$seeds/demo/sample_target.obj" "$seeds/project-head.obj"
{
  printf '{"format": "mien-project", "version": 1, "meshes": [{"role": "template", "path": "%s"}],\n' "$seeds/project-head.obj"
  printf ' "landmarks": {"template": %s},\n' "$(cat "$seeds/demo/sample_target_landmarks.json")"
  printf ' "options": {"fit.iterations": "20"}, "fit_mask": {"exclude": [1, 2], "include": []},\n'
  printf ' "fit_pins": [{"vertex": 3, "position": [0, 1, 2]}]}\n'
} > "$seeds/project/referenced.mien"
{
  printf '{"format": "mien-project", "version": 1, "meshes": [{"role": "template", "embedded": "glb", "data": "'
  base64 -w0 "$seeds/demo/sample_template.glb"
  printf '"}], "landmarks": {}}\n'
} > "$seeds/project/embedded.mien"
# Beside the heads (thousands of vertices, with shapes and rigs), a 3 x 3 grid of quads with UVs in each
# format: small inputs run hundreds of times faster, so most mutations go into the readers' structure.
printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0.2\nv 2 1 0\nv 0 2 0\nv 1 2 0\nv 2 2 0\n' > "$seeds/grid.obj"
printf 'vt 0 0\nvt 0.5 0\nvt 1 0\nvt 0 0.5\nvt 0.5 0.5\nvt 1 0.5\nvt 0 1\nvt 0.5 1\nvt 1 1\n' >> "$seeds/grid.obj"
printf 'f 1/1 2/2 5/5 4/4\nf 2/2 3/3 6/6 5/5\nf 4/4 5/5 8/8 7/7\nf 5/5 6/6 9/9 8/8\n' >> "$seeds/grid.obj"
for f in obj gltf glb fbx dae ply stl; do
  ASAN_OPTIONS=detect_leaks=0 "$cli" sample --out "$seeds/sample_head.$f" --vertices 2000 > /dev/null 2>&1 ||
    { echo "make_seeds: mien-cli sample .$f failed" >&2; exit 1; }
  if [ "$f" != obj ]; then
    ASAN_OPTIONS=detect_leaks=0 "$cli" convert "$seeds/grid.obj" "$seeds/grid.$f" > /dev/null 2>&1 ||
      { echo "make_seeds: mien-cli convert to .$f failed" >&2; exit 1; }
  fi
  seed "import_$f" "$seeds/sample_head.$f" "$seeds/grid.$f" "$src"/tests/data/bad/*."$f" "$seeds"/demo/*."$f"
done
seed structure_glb "$seeds"/import_glb/*
seed structure_fbx "$seeds"/import_fbx/*
seed import_obj "$data/mediapipe-canonical/canonical_face_model.obj"
seed import_off "$src"/tests/data/bad/*.off
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n4 1 3 2 0\n' > "$seeds/import_off/quad.off"
rm -f "$seeds"/import_gltf/*.bin  # a .gltf's buffers are separate files, which the in-memory reader refuses
echo "make_seeds: $(find "$seeds" -mindepth 2 -type f | wc -l) seed files in $seeds"
