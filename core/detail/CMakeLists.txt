find_package(muparser REQUIRED)  # Debian's libmuparser-dev: user pattern formulas
find_package(OpenMP REQUIRED)
mien_core_module(detail
  SOURCES pattern.cpp pattern_dispatch.cpp region.cpp subdivide_region.cpp detail_layer.cpp detail_map.cpp
  DEPS mien::spatial
  PRIVATE_DEPS muparser::muparser OpenMP::OpenMP_CXX)
# The formula and region readers (not the pattern kernel).
mien_fuzz_coverage(mien_core_detail SOURCES pattern.cpp region.cpp)
# The pattern kernel three times: the baseline instruction set, AVX2 + FMA and AVX-512, chosen at run time.
add_library(mien_detail_kernel_baseline OBJECT pattern_kernel.cpp)
target_compile_definitions(mien_detail_kernel_baseline PRIVATE MIEN_KERNEL_NAME=patternKernelBaseline)
set(kernels mien_detail_kernel_baseline)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_library(mien_detail_kernel_avx2 OBJECT pattern_kernel.cpp)
  target_compile_definitions(mien_detail_kernel_avx2 PRIVATE MIEN_KERNEL_NAME=patternKernelAvx2)
  target_compile_options(mien_detail_kernel_avx2 PRIVATE -mavx2 -mfma)
  add_library(mien_detail_kernel_avx512 OBJECT pattern_kernel.cpp)
  target_compile_definitions(mien_detail_kernel_avx512 PRIVATE MIEN_KERNEL_NAME=patternKernelAvx512)
  # GCC 12 warns inside its own avx512fintrin.h when Eigen uses it: not our code.
  target_compile_options(mien_detail_kernel_avx512 PRIVATE -mavx512f -mavx512dq -mavx2 -mfma -Wno-uninitialized
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  list(APPEND kernels mien_detail_kernel_avx2 mien_detail_kernel_avx512)
  target_compile_definitions(mien_core_detail PRIVATE MIEN_HAVE_X86_KERNELS)
endif()
foreach(k ${kernels})
  target_include_directories(${k} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${k} PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX mien_warnings)
  set_target_properties(${k} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_sources(mien_core_detail PRIVATE $<TARGET_OBJECTS:${k}>)
endforeach()
