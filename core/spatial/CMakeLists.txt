find_package(OpenMP REQUIRED)
mien_core_module(spatial
  SOURCES point_index.cpp triangle_index.cpp
  DEPS mien::mesh
  PRIVATE_DEPS mien_flann OpenMP::OpenMP_CXX)
