mien_core_module(tears SOURCES mls.cpp drip.cpp shed.cpp DEPS mien::detail mien::spatial)
