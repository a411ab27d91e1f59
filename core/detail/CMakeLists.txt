find_package(muparser REQUIRED)  # Debian's libmuparser-dev: user pattern formulas
find_package(OpenMP REQUIRED)
mien_core_module(detail
  SOURCES pattern.cpp region.cpp subdivide_region.cpp detail_layer.cpp
  DEPS mien::spatial
  PRIVATE_DEPS muparser::muparser OpenMP::OpenMP_CXX)
