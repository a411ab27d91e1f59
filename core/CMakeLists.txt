# One static library per module, linked one way (DESIGN.md):
# base <- mesh <- spatial <- {transfer, rig} <- sample <- io <- project
function(mien_core_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(mien_core_${name} STATIC ${M_SOURCES})
  add_library(mien::${name} ALIAS mien_core_${name})
  target_include_directories(mien_core_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mien_core_${name} PUBLIC ${M_DEPS} PRIVATE mien_warnings ${M_PRIVATE_DEPS})
  set_target_properties(mien_core_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

add_subdirectory(base)
add_subdirectory(mesh)
add_subdirectory(spatial)
add_subdirectory(transfer)
add_subdirectory(rig)
add_subdirectory(sample)
add_subdirectory(io)
add_subdirectory(project)
