configure_file(build_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/base/build_config.h @ONLY)
mien_core_module(base
  SOURCES errors.cpp parallel.cpp progress.cpp
  DEPS Eigen3::Eigen Threads::Threads)
target_include_directories(mien_core_base PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
mien_fuzz_coverage(mien_core_base)
