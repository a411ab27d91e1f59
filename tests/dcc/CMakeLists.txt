# Exported files opened by the tools riggers use: the Khronos glTF validator and Blender (headless).
# Label `dcc`. The tools come from scripts/install-deps --test; a missing tool fails its test with a
# message saying how to install it, it is never skipped.
set(DCC_DIR ${CMAKE_CURRENT_BINARY_DIR}/files)
set(GLTF_FILES ${DCC_DIR}/sample_template.glb ${DCC_DIR}/sample_target.glb ${DCC_DIR}/sample_template.gltf
  ${DCC_DIR}/sample_target_transferred.glb ${DCC_DIR}/sample_rig.glb ${DCC_DIR}/sample_detail.glb ${DCC_DIR}/sample_tears.glb
  ${DCC_DIR}/sample_target_performance.glb)
set(FBX_FILES ${DCC_DIR}/sample_template.fbx ${DCC_DIR}/sample_target.fbx ${DCC_DIR}/sample_target_transferred.fbx
  ${DCC_DIR}/sample_rig.fbx ${DCC_DIR}/sample_detail.fbx ${DCC_DIR}/sample_tears.fbx ${DCC_DIR}/sample_target_performance.fbx)
set(cli "'$<TARGET_FILE:mien-cli>'")
set(make_files "rm -rf '${DCC_DIR}' && ${cli} demo --out '${DCC_DIR}' --vertices 4000 && ${cli} convert '${DCC_DIR}/sample_template.glb' '${DCC_DIR}/sample_template.gltf' && ${cli} info --json '${DCC_DIR}/sample_target_transferred.glb' > '${DCC_DIR}/sample_target_transferred_info.json'")
if(MIEN_HAVE_SHARED_DATA)
  string(APPEND make_files " && '$<TARGET_FILE:mien-cli>' convert '${MIEN_SHARED_DATA}/ict-facekit/generic_neutral_mesh.obj' '${DCC_DIR}/ict_neutral.glb'")
  list(APPEND GLTF_FILES ${DCC_DIR}/ict_neutral.glb)
  # facecap's captured take driving the ICT head, which got facecap's shapes by transfer (scripts/facecap-take).
  string(APPEND make_files " && sh '${PROJECT_SOURCE_DIR}/scripts/facecap-take' '$<TARGET_FILE:mien-cli>' '${MIEN_SHARED_DATA}' '${DCC_DIR}'")
  list(APPEND GLTF_FILES ${DCC_DIR}/ict_facecap_take.glb)
  list(APPEND FBX_FILES ${DCC_DIR}/ict_facecap_take.fbx)
endif()
# Each transferred head again with sparse and with dense morph targets (the ICT one needs the shared data).
set(SPARSE_PAIRS ${DCC_DIR}/sample_transferred_sparse.glb ${DCC_DIR}/sample_transferred_dense.glb)
if(MIEN_HAVE_SHARED_DATA)
  string(APPEND make_files " && sh '${CMAKE_CURRENT_SOURCE_DIR}/make_sparse_files.sh' ${cli} '${DCC_DIR}' '${MIEN_SHARED_DATA}'")
  list(APPEND SPARSE_PAIRS ${DCC_DIR}/ict_transferred_sparse.glb ${DCC_DIR}/ict_transferred_dense.glb)
else()
  string(APPEND make_files " && sh '${CMAKE_CURRENT_SOURCE_DIR}/make_sparse_files.sh' ${cli} '${DCC_DIR}'")
endif()
list(APPEND GLTF_FILES ${SPARSE_PAIRS})
# The demo's rig in every export preset, and the transferred heads for the web (make_preset_files.sh).
string(APPEND make_files " && sh '${CMAKE_CURRENT_SOURCE_DIR}/make_preset_files.sh' ${cli} '${DCC_DIR}'")
set(PRESET_GLTF ${DCC_DIR}/sample_rig_web.glb ${DCC_DIR}/sample_rig_godot.glb ${DCC_DIR}/sample_rig_blender.glb
  ${DCC_DIR}/sample_transferred_web.glb)
if(MIEN_HAVE_SHARED_DATA)
  list(APPEND PRESET_GLTF ${DCC_DIR}/ict_transferred_web.glb)
endif()
list(APPEND GLTF_FILES ${PRESET_GLTF})
list(APPEND FBX_FILES ${DCC_DIR}/sample_rig_unreal.fbx ${DCC_DIR}/sample_rig_unity.fbx)
# The files are the demo's GLBs (and the transferred ICT head) written with --preset godot: Godot
# before 4.1 misreads sparse accessors (docs/formats.md, Presets).
set(GODOT_FILES)
foreach(name sample_template sample_target sample_target_transferred sample_rig sample_detail sample_tears sample_target_performance)
  list(APPEND GODOT_FILES ${DCC_DIR}/godot/${name}.glb)
endforeach()
if(MIEN_HAVE_SHARED_DATA)
  list(APPEND GODOT_FILES ${DCC_DIR}/godot/ict_transferred_sparse.glb)
endif()
add_test(NAME dcc_make_files COMMAND sh -c "${make_files}")
set_tests_properties(dcc_make_files PROPERTIES FIXTURES_SETUP dcc_files LABELS dcc COST 80)  # early: 16 tests wait on it

function(mien_tool_test name program hint)
  if(program)
    add_test(NAME ${name} COMMAND ${ARGN})
  else()
    add_test(NAME ${name} COMMAND sh -c "echo '${hint}' >&2; exit 1")
  endif()
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED dcc_files LABELS dcc)
endfunction()

find_program(NODE_EXECUTABLE node)
set(VALIDATOR_DIR ${PROJECT_SOURCE_DIR}/.tools/node_modules/gltf-validator)
mien_tool_test(dcc_gltf_validator "${NODE_EXECUTABLE}" "node not found: run scripts/install-deps --test"
  ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs ${VALIDATOR_DIR} ${GLTF_FILES} ${GODOT_FILES})

# A web client: three.js's GLTFLoader in headless Chromium loads every GLB, with its morph targets,
# skins and clips, and plays each clip; the sparse files' offsets are the dense files'.
find_program(CHROMIUM_EXECUTABLE chromium-headless-shell)
set(GLB_FILES ${GLTF_FILES})
list(FILTER GLB_FILES INCLUDE REGEX "\\.glb$")
mien_tool_test(dcc_threejs "${CHROMIUM_EXECUTABLE}" "chromium-headless-shell not found: run scripts/install-deps --test"
  ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/three_check.mjs ${PROJECT_SOURCE_DIR}/.tools/node_modules/three
  ${CHROMIUM_EXECUTABLE} $<TARGET_FILE:mien-cli> ${GLB_FILES})

# Frames: three.js draws each file's first clip at fixed times with the camera of Mien's viewport, and
# `mien --time T --screenshot --viewport-only` the same poses; their silhouettes must match
# (compare_frames.py: IoU at least 0.99, and nearer the same time's than the rest pose's).
find_program(SYSTEM_PYTHON python3)
set(FRAME_CASES "sample_template.glb front 0 1.0" "sample_target.glb front 0 1.0" "sample_target_transferred.glb side 0 0.6"
  "sample_rig.glb front 0 1.0" "sample_detail.glb front 0 0.5" "sample_tears.glb front 0 1.0" "sample_target_performance.glb side 0 2.0")
if(MIEN_HAVE_SHARED_DATA)
  list(APPEND FRAME_CASES "ict_transferred_sparse.glb side 0 8.1")  # at 8.1 s: jawOpen
endif()
foreach(case ${FRAME_CASES})
  string(REPLACE " " ";" args "${case}")
  list(POP_FRONT args file view)
  string(REGEX REPLACE "\\.glb$" "" stem "${file}")
  mien_tool_test(dcc_threejs_frames_${stem} "${CHROMIUM_EXECUTABLE}" "chromium-headless-shell not found: run scripts/install-deps --test"
    ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_frames.py $<TARGET_FILE:mien> $<TARGET_FILE:mien-cli> ${NODE_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/.tools/node_modules/three ${CHROMIUM_EXECUTABLE} ${DCC_DIR}/${file} ${view} 0.99 ${args})
endforeach()

find_program(BLENDER_EXECUTABLE blender)

# A real engine: Godot 3's glTF importer (headless editor) imports every GLB; a script it runs finds
# each blend shape, bone and clip, and plays the clips.
find_program(GODOT_EXECUTABLE godot3-server)
mien_tool_test(dcc_godot "${GODOT_EXECUTABLE}" "godot3-server not found: run scripts/install-deps --test"
  ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_godot.py ${GODOT_EXECUTABLE} $<TARGET_FILE:mien-cli> ${GODOT_FILES})

mien_tool_test(dcc_blender_import "${BLENDER_EXECUTABLE}" "blender not found: run scripts/install-deps --test"
  ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_blender.py ${BLENDER_EXECUTABLE} ${GLTF_FILES} ${FBX_FILES})
set_tests_properties(dcc_blender_import PROPERTIES COST 70)

# Sparse morph targets read by Blender's importer as the dense file's, and smaller.
mien_tool_test(dcc_blender_sparse_morphs "${BLENDER_EXECUTABLE}" "blender not found: run scripts/install-deps --test"
  ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_blender_sparse.py ${BLENDER_EXECUTABLE} ${SPARSE_PAIRS})

# The Unreal and Unity presets' FBX imported into Blender with the importer options those engines'
# users set: upright, to scale, smooth with custom normals, every shape, bone and clip, the influences.
mien_tool_test(dcc_blender_engine_fbx "${BLENDER_EXECUTABLE}" "blender not found: run scripts/install-deps --test"
  ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_blender_engine_fbx.py ${BLENDER_EXECUTABLE}
  unreal=${DCC_DIR}/sample_rig_unreal.fbx unity=${DCC_DIR}/sample_rig_unity.fbx)

# The reverse direction: FBX written by Blender's exporter, read by Mien.
mien_tool_test(dcc_blender_fbx_to_mien "${BLENDER_EXECUTABLE}" "blender not found: run scripts/install-deps --test"
  ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_blender_fbx.py ${BLENDER_EXECUTABLE} $<TARGET_FILE:mien-cli>
  ${DCC_DIR}/sample_template.glb ${DCC_DIR}/sample_target.fbx)

if(MIEN_HAVE_SHARED_DATA)
  # The take plays in Blender: every shape key of the transferred shapes keyed at all 335 captured
  # frames, with the captured weights.
  mien_tool_test(dcc_blender_take "${BLENDER_EXECUTABLE}" "blender not found: run scripts/install-deps --test"
    ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_blender_take.py ${BLENDER_EXECUTABLE}
    ${MIEN_SHARED_DATA}/facecap/facecap_take001_weights.csv ${DCC_DIR}/ict_facecap_take.glb ${DCC_DIR}/ict_facecap_take.fbx)
endif()
