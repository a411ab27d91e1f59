cmake_minimum_required(VERSION 3.25)
project(Mien VERSION 0.1.0 DESCRIPTION "Facial rigging and expression retargeting workstation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MIEN_BUILD_GUI "Build the Qt workstation (mien) and the widgets library" ON)
set(MIEN_WITH_CERES AUTO CACHE STRING "Use Ceres for the correspondence refine: ON, OFF or AUTO")
set_property(CACHE MIEN_WITH_CERES PROPERTY STRINGS ON OFF AUTO)
option(MIEN_BUILD_TESTS "Build the test suite" ON)
option(MIEN_BUILD_BENCH "Build the Google Benchmark programs under tests/bench" ON)
option(MIEN_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
set(MIEN_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (scripts/test does)")
if(MIEN_SANITIZE)
  # Any report is fatal, so a test that triggers one fails; frame pointers keep the stacks readable.
  add_compile_options(-fsanitize=${MIEN_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MIEN_SANITIZE})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's flow analysis under the sanitizers reports uninitialised values inside library templates
    # that the plain build does not (a known false positive); the sanitizers check at run time instead.
    add_compile_options(-Wno-maybe-uninitialized)
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND MIEN_SANITIZE MATCHES "undefined")
    # UndefinedBehaviorSanitizer on Mien's code, not inside the system's header-only libraries, whose
    # instrumented small functions clang no longer inlines (tests/sanitizers/ubsan_ignore.txt says more).
    add_compile_options(-fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/sanitizers/ubsan_ignore.txt)
  endif()
  message(STATUS "Mien: sanitizers ${MIEN_SANITIZE}")
endif()
# libFuzzer targets under tests/fuzz (clang only; scripts/fuzz sets this up).
option(MIEN_FUZZ "Build the libFuzzer targets (needs clang; the code they explore gets fuzzer coverage instrumentation)" OFF)
if(MIEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MIEN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
endif()
# mien_fuzz_coverage(TARGET [SOURCES ...]): with MIEN_FUZZ, builds the target (or only those of its
# sources) with libFuzzer's coverage instrumentation. Only the code the fuzz targets explore gets it
# (the readers and parsers: core/base, io, project and the parts of core/mesh and core/detail they
# call): the instrumented comparisons make numeric code about three times slower, and every test of
# the sanitized tree would pay that for no coverage the fuzzers use (docs/testing.md, "Fuzzing").
function(mien_fuzz_coverage target)
  cmake_parse_arguments(F "" "" "SOURCES" ${ARGN})
  if(NOT MIEN_FUZZ)
    return()
  endif()
  if(F_SOURCES)
    set_source_files_properties(${F_SOURCES} TARGET_DIRECTORY ${target} PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  else()
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# Build speed: MIEN_DEBUG_INFO=lines keeps only line tables in RelWithDebInfo builds (enough for
# backtraces and sanitizer reports; a third less compile time on this code, heavy in Eigen templates).
# scripts/test and scripts/fuzz use it; scripts/build keeps the full debug information. (Precompiled
# headers were measured too: slower, as each target's header takes longer to make than it saves.)
set(MIEN_DEBUG_INFO "full" CACHE STRING "Debug information in RelWithDebInfo builds: full or lines")
set_property(CACHE MIEN_DEBUG_INFO PROPERTY STRINGS full lines)
if(MIEN_DEBUG_INFO STREQUAL "lines")
  string(REPLACE "-g" "-g1" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
elseif(NOT MIEN_DEBUG_INFO STREQUAL "full")
  message(FATAL_ERROR "MIEN_DEBUG_INFO is full or lines, not ${MIEN_DEBUG_INFO}")
endif()

# Warnings apply to Mien's own targets only; third-party headers come in as SYSTEM.
add_library(mien_warnings INTERFACE)
target_compile_options(mien_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${MIEN_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)              # Debian ships no version file
find_package(assimp 5.2 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)               # FBX arrays are zlib-compressed
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
# FLANN's C++ API is header-only; its compressed-index code needs lz4 and nothing else.
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
add_library(mien_flann INTERFACE)
target_include_directories(mien_flann SYSTEM INTERFACE ${FLANN_INCLUDE_DIR})
target_link_libraries(mien_flann INTERFACE PkgConfig::LZ4)
# tinygltf: Debian ships it as a shared library built on nlohmann-json and stb.
find_package(TinyGLTF 2.7 REQUIRED)
# CHOLMOD (SuiteSparse; Ceres is built on it too): the supernodal Cholesky of the bone-heat weights.
# Debian's SuiteSparse 5 ships no CMake or pkg-config files.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(mien_cholmod INTERFACE)
target_include_directories(mien_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(mien_cholmod INTERFACE ${CHOLMOD_LIBRARY})

set(MIEN_HAVE_CERES OFF)
if(NOT MIEN_WITH_CERES STREQUAL "OFF")
  if(MIEN_WITH_CERES STREQUAL "ON")
    find_package(Ceres 2.1 REQUIRED)
  else()
    find_package(Ceres 2.1 QUIET)
  endif()
  if(Ceres_FOUND)
    set(MIEN_HAVE_CERES ON)
  endif()
endif()
message(STATUS "Mien: Ceres refine ${MIEN_HAVE_CERES} (MIEN_WITH_CERES=${MIEN_WITH_CERES})")
if(MIEN_HAVE_CERES)
  set(MIEN_CERES_DESCRIPTION "${Ceres_VERSION}")
else()
  set(MIEN_CERES_DESCRIPTION "not used (the Eigen refine serves)")
endif()
# OpenMesh ships no version file; its config header holds the version.
find_path(OPENMESH_HEADER_DIR OpenMesh/Core/System/config.h REQUIRED)
file(STRINGS "${OPENMESH_HEADER_DIR}/OpenMesh/Core/System/config.h" _om REGEX "^#define OM_VERSION 0x")
string(REGEX REPLACE ".*0x([0-9a-fA-F])([0-9a-fA-F][0-9a-fA-F]).*" "\\1;\\2" _om "${_om}")
list(GET _om 0 _om_major)
list(GET _om 1 _om_minor)
math(EXPR _om_minor "0x${_om_minor}")
set(MIEN_OPENMESH_VERSION "${_om_major}.${_om_minor}")
find_package(flann QUIET)  # for its version only; the headers are used directly (see mien_flann)

set(MIEN_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of real head meshes used by tests and benchmarks")
if(EXISTS "${MIEN_SHARED_DATA}/ict-facekit/generic_neutral_mesh.obj")
  set(MIEN_HAVE_SHARED_DATA ON)
  message(STATUS "Mien: real-mesh tests use ${MIEN_SHARED_DATA}")
else()
  set(MIEN_HAVE_SHARED_DATA OFF)
  message(WARNING "Mien: ${MIEN_SHARED_DATA} not found: the tests on real head meshes are NOT registered")
endif()

add_subdirectory(core)
if(MIEN_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent LinguistTools)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

# The API reference of core/ (docs/architecture.md, "API reference"): `--target docs`. The test
# docs_api builds it with documentation errors as failures (Doxygen from scripts/install-deps --test).
find_package(Doxygen QUIET)
set(MIEN_DOCS_OUT "${CMAKE_CURRENT_BINARY_DIR}/docs/api")
foreach(_werror NO YES)
  set(MIEN_DOCS_WARN_AS_ERROR ${_werror})
  configure_file(docs/Doxyfile.in docs/Doxyfile_werror_${_werror} @ONLY)
endforeach()
if(DOXYGEN_FOUND)
  add_custom_target(docs COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/docs/Doxyfile_werror_NO
    COMMENT "Mien: the API reference in ${MIEN_DOCS_OUT}/html/index.html" VERBATIM)
endif()

if(MIEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MIEN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
