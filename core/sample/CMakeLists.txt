mien_core_module(sample SOURCES sample_head.cpp DEPS mien::mesh)
