find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

add_library(mien_test_support STATIC support/fixtures.cpp support/temp_dir.cpp)
target_include_directories(mien_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mien_test_support PUBLIC mien::io mien::sample GTest::gtest PRIVATE mien_warnings)
target_compile_definitions(mien_test_support PUBLIC
  MIEN_SHARED_DATA="${MIEN_SHARED_DATA}"
  MIEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# mien_test(NAME SOURCES ... [LIBS ...] [LABELS ...] [COST C])
# COST: ctest starts the tests of highest cost first. On a clean clone it has no timings of earlier
# runs and would otherwise start them in the order they are listed, leaving the longest (listed
# last) to run on alone at the end; the costs given are about each test case's seconds in the
# sanitized tree (gtest_discover_tests gives the COST to every case it finds).
function(mien_test name)
  cmake_parse_arguments(T "" "COST" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE mien_test_support GTest::gtest_main mien_warnings ${T_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}" COST ${T_COST})
endfunction()

mien_test(core_base_test SOURCES core/base/progress_test.cpp core/base/parallel_test.cpp LABELS unit)
mien_test(core_mesh_test SOURCES core/mesh/polygons_test.cpp core/mesh/face_mesh_test.cpp core/mesh/cleanup_test.cpp
  core/mesh/scene_test.cpp core/mesh/vertex_clustering_test.cpp core/mesh/transform_scene_test.cpp
  core/mesh/landmark_names_test.cpp LIBS mien::sample LABELS unit)
mien_test(core_spatial_test SOURCES core/spatial/point_index_test.cpp core/spatial/triangle_index_test.cpp
  LIBS mien::spatial LABELS unit)
mien_test(core_sample_test SOURCES core/sample/sample_head_test.cpp LIBS mien::spatial LABELS unit)
find_package(OpenEXR CONFIG REQUIRED)  # the image tests read the maps back
find_package(PNG REQUIRED)
mien_test(core_io_test SOURCES core/io/atomic_file_test.cpp core/io/obj_format_test.cpp core/io/off_format_test.cpp core/io/gltf_format_test.cpp core/io/fbx_format_test.cpp
  core/io/assimp_import_test.cpp core/io/round_trip_test.cpp core/io/landmarks_io_test.cpp core/io/bad_input_test.cpp core/io/detail_io_test.cpp core/io/tears_io_test.cpp core/io/performance_io_test.cpp core/io/image_io_test.cpp core/io/export_preset_test.cpp
  LIBS mien::spatial OpenEXR::OpenEXR PNG::PNG assimp::assimp LABELS unit)

mien_test(core_rig_test SOURCES core/rig/clustering_test.cpp core/rig/auto_rig_test.cpp core/rig/fit_bones_test.cpp
  core/rig/skin_weights_test.cpp LIBS mien::rig mien::sample LABELS unit)
mien_test(core_tears_test SOURCES core/tears/mls_test.cpp core/tears/drip_test.cpp core/tears/shed_test.cpp core/tears/tear_bake_test.cpp
  LIBS mien::tears mien::sample LABELS unit)
mien_test(core_detail_test SOURCES core/detail/pattern_test.cpp core/detail/detail_layer_test.cpp core/detail/detail_map_test.cpp
  LIBS mien::detail mien::sample LABELS unit)
mien_test(core_transfer_test SOURCES core/transfer/align_test.cpp core/transfer/fit_test.cpp
  core/transfer/expression_clip_test.cpp core/transfer/displacement_field_test.cpp core/transfer/openings_test.cpp
  core/transfer/transfer_stage_test.cpp core/transfer/auto_landmarks_test.cpp
  LIBS mien::transfer mien::sample mien::io LABELS unit)
mien_test(core_anim_test SOURCES core/anim/handle_deform_test.cpp core/anim/shape_edit_test.cpp core/anim/performance_test.cpp
  LIBS mien::anim mien::sample LABELS unit)
mien_test(core_project_test SOURCES core/project/project_file_test.cpp core/project/replace_mesh_test.cpp core/project/workflow_test.cpp LIBS mien::project mien::sample LABELS unit)
# A million-vertex head through every long stage, each cancelled half-way (minutes).
add_executable(large_head_test core/large_head_test.cpp)
target_link_libraries(large_head_test PRIVATE mien_test_support GTest::gtest_main mien_warnings mien::project mien::rig
  mien::transfer)
gtest_discover_tests(large_head_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "slow" COST 50 TIMEOUT 900)

if(MIEN_HAVE_SHARED_DATA)
  mien_test(real_mesh_test SOURCES core/io/real_mesh_test.cpp LIBS mien::spatial LABELS real-data)
  mien_test(real_rig_test SOURCES core/rig/real_rig_test.cpp LIBS mien::rig mien::io nlohmann_json::nlohmann_json LABELS real-data)
  mien_test(real_performance_test SOURCES core/anim/real_performance_test.cpp LIBS mien::anim mien::io LABELS real-data)
  mien_test(ict_transfer_test SOURCES core/transfer/ict_transfer_test.cpp LIBS mien::transfer nlohmann_json::nlohmann_json
    LABELS real-data COST 100)
  target_compile_definitions(ict_transfer_test PRIVATE MIEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The evaluation of expression transfer on remeshed heads (CGAL's isotropic remeshing, tests only).
  find_package(CGAL 5.5 REQUIRED)
  add_library(mien_test_remesh STATIC support/remesh.cpp)
  target_include_directories(mien_test_remesh PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mien_test_remesh PUBLIC mien::base PRIVATE CGAL::CGAL)
  mien_test(transfer_eval_test SOURCES core/transfer/transfer_eval_test.cpp LIBS mien::transfer mien_test_remesh
    nlohmann_json::nlohmann_json LABELS "real-data" COST 150)
  target_compile_definitions(transfer_eval_test PRIVATE MIEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Automatic landmarks on remeshed, posed and scaled ICT identities, the exaggerated identity and facecap.
  mien_test(auto_landmarks_eval_test SOURCES core/transfer/auto_landmarks_eval_test.cpp LIBS mien::transfer mien_test_remesh
    nlohmann_json::nlohmann_json LABELS "real-data" COST 60)
  target_compile_definitions(auto_landmarks_eval_test PRIVATE MIEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The command-line tool, run as a user would (exit codes, messages, no partial files).
add_executable(cli_test app/cli_test.cpp app/corpus_test.cpp app/corpus.cpp app/demo_golden_test.cpp)
target_link_libraries(cli_test PRIVATE mien_test_support GTest::gtest_main mien_warnings nlohmann_json::nlohmann_json)
find_program(NODE_EXECUTABLE node)  # the Khronos validator of the corpus test (scripts/install-deps --test)
if(NOT NODE_EXECUTABLE)
  set(NODE_EXECUTABLE "")
endif()
target_compile_definitions(cli_test PRIVATE MIEN_CLI="$<TARGET_FILE:mien-cli>" MIEN_NODE="${NODE_EXECUTABLE}"
  MIEN_VALIDATE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/dcc/validate_gltf.mjs"
  MIEN_VALIDATOR_DIR="${PROJECT_SOURCE_DIR}/.tools/node_modules/gltf-validator")
add_dependencies(cli_test mien-cli)
gtest_discover_tests(cli_test TEST_FILTER "Cli.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cli")
# The demo's outputs against the kept fingerprint (tests/data/golden): behaviour unchanged by a refactor.
gtest_discover_tests(cli_test TEST_FILTER "DemoGolden.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cli")
gtest_discover_tests(cli_test TEST_FILTER "CliSlow.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "slow" COST 20)
gtest_discover_tests(cli_test TEST_FILTER "CliCorpus.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cli;corpus" COST 90)

add_subdirectory(dcc)

# Batch retargeting through a real single-node Slurm that the script starts and stops itself
# (slurm-wlm and munge from scripts/install-deps --test; a missing one fails the test, saying so).
# With the shared data, the six ICT-FaceKit identities run as a second array (said at configure time otherwise).
if(MIEN_HAVE_SHARED_DATA)
  add_test(NAME slurm_batch COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/batch/slurm_batch_test.sh $<TARGET_FILE:mien-cli> ${MIEN_SHARED_DATA})
else()
  message(WARNING "Mien: slurm_batch runs the sample heads only: the ICT-FaceKit identities need ${MIEN_SHARED_DATA}")
  add_test(NAME slurm_batch COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/batch/slurm_batch_test.sh $<TARGET_FILE:mien-cli>)
endif()
set_tests_properties(slurm_batch PROPERTIES LABELS "slurm;cli" TIMEOUT 900 RUN_SERIAL TRUE COST 80)
if(MIEN_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test LinguistTools)
  add_subdirectory(widgets)
  # Every user-visible string is in the German and Chinese files, translated: lupdate reads the
  # sources afresh and the script compares.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME translations_complete
    COMMAND sh -c "\"$0\" -silent -no-obsolete \"$1/widgets\" \"$1/app/gui\" -ts \"$2/fresh_zh_CN.ts\" && \"$3\" \"$1/scripts/translate.py\" --check --against \"$2/fresh_zh_CN.ts\""
            $<TARGET_FILE:Qt6::lupdate> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(translations_complete PROPERTIES LABELS "style")
endif()
if(MIEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The checked-in style (.clang-format): a source file that strays from it fails this test.
find_program(CLANG_FORMAT_EXECUTABLE NAMES clang-format clang-format-14)
file(GLOB_RECURSE MIEN_STYLE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.h
  ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h)
if(CLANG_FORMAT_EXECUTABLE)
  add_test(NAME style_clang_format COMMAND ${CLANG_FORMAT_EXECUTABLE} --dry-run --Werror ${MIEN_STYLE_SOURCES})
else()
  add_test(NAME style_clang_format COMMAND sh -c "echo 'clang-format not found: run scripts/install-deps --test' >&2; exit 1")
endif()
set_tests_properties(style_clang_format PROPERTIES LABELS style)
# No function over 100 lines in core/, app/ or widgets/ but those still listed in
# scripts/function_size_allow.txt, which may only shrink (counted as clang-tidy's
# readability-function-size counts).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME style_function_size COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/function_size.py --check)
set_tests_properties(style_function_size PROPERTIES LABELS style)
# The checked-in .clang-tidy set over core/, app/ and widgets/ (scripts/tidy.py): any finding fails.
find_program(CLANG_TIDY_EXECUTABLE NAMES clang-tidy-14 clang-tidy)
if(CLANG_TIDY_EXECUTABLE)
  add_test(NAME style_clang_tidy COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/tidy.py --build ${PROJECT_BINARY_DIR} --jobs 2)
else()
  add_test(NAME style_clang_tidy COMMAND sh -c "echo 'clang-tidy not found: run scripts/install-deps --test' >&2; exit 1")
endif()
set_tests_properties(style_clang_tidy PROPERTIES LABELS slow PROCESSORS 2 COST 240)
# The API reference builds without a documentation error (a \param naming no parameter, a broken
# reference): the header comments stay true to the declarations.
if(DOXYGEN_FOUND)
  add_test(NAME docs_api COMMAND Doxygen::doxygen ${PROJECT_BINARY_DIR}/docs/Doxyfile_werror_YES)
else()
  add_test(NAME docs_api COMMAND sh -c "echo 'doxygen not found: run scripts/install-deps --test' >&2; exit 1")
endif()
set_tests_properties(docs_api PROPERTIES LABELS style)
