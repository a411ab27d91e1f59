mien_core_module(tears
  SOURCES mls.cpp
  DEPS mien::detail mien::spatial)
