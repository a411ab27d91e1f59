mien_core_module(anim
  SOURCES handle_deform.cpp mirror_map.cpp shape_edit.cpp performance.cpp
  DEPS mien::spatial mien::rig)
find_package(OpenMP REQUIRED)
target_link_libraries(mien_core_anim PRIVATE OpenMP::OpenMP_CXX)
