mien_core_module(sample SOURCES sample_head.cpp sample_performance.cpp DEPS mien::mesh mien::anim)
