mien_core_module(rig
  SOURCES clustering.cpp skin_weights.cpp skinning.cpp auto_rig.cpp rig_clips.cpp fit_bones.cpp rig_stage.cpp
  DEPS mien::spatial)
find_package(OpenMP REQUIRED)
target_link_libraries(mien_core_rig PRIVATE OpenMP::OpenMP_CXX mien_cholmod)
