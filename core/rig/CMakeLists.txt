mien_core_module(rig
  SOURCES clustering.cpp
  DEPS mien::spatial)
