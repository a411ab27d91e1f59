mien_core_module(tears
  SOURCES mls.cpp drip.cpp
  DEPS mien::detail mien::spatial)
