mien_core_module(tears
  SOURCES mls.cpp drip.cpp shed.cpp tear_bake.cpp
  DEPS mien::detail mien::spatial mien::rig)
