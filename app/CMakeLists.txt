find_package(CLI11 2.1 REQUIRED)
add_executable(mien-cli cli/main.cpp cli/commands.cpp cli/transfer_command.cpp cli/rig_command.cpp cli/detail_command.cpp cli/tears_command.cpp cli/animate_command.cpp cli/batch_command.cpp cli/landmarks_command.cpp)
target_link_libraries(mien-cli PRIVATE mien::project mien::io mien::sample mien::transfer mien::rig mien::detail mien::tears mien::anim CLI11::CLI11 nlohmann_json::nlohmann_json mien_warnings)

if(MIEN_BUILD_GUI)
  add_executable(mien gui/main.cpp)
  target_link_libraries(mien PRIVATE mien_widgets mien_warnings)
  set_target_properties(mien PROPERTIES AUTOMOC ON)
endif()
