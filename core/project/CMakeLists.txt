mien_core_module(project
  SOURCES project.cpp project_file.cpp workflow.cpp
  DEPS mien::io mien::transfer
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
mien_fuzz_coverage(mien_core_project)
