add_library(mien_widgets STATIC
  viewport/camera.cpp viewport/camera.h
  viewport/mesh_drawable.cpp viewport/mesh_drawable.h
  viewport/viewport.cpp viewport/viewport.h viewport/tool.h viewport/selection_tools.cpp viewport/selection_tools.h
  viewport/landmark_tool.cpp viewport/landmark_tool.h viewport/pin_tool.cpp viewport/pin_tool.h viewport/pose_tool.cpp viewport/pose_tool.h viewport/sculpt_tool.cpp viewport/sculpt_tool.h viewport/layer_tool.cpp viewport/layer_tool.h
  viewport/split_view.cpp viewport/split_view.h
  dialogs/io_dialogs.cpp dialogs/io_dialogs.h dialogs/preferences_dialog.cpp dialogs/preferences_dialog.h
  document/document.cpp document/document.h document/commands.cpp document/commands.h document/autosave.cpp document/autosave.h
  document/timeline.cpp document/timeline.h docks/timeline_dock.cpp docks/timeline_dock.h
  docks/scene_dock.cpp docks/scene_dock.h docks/landmark_dock.cpp docks/landmark_dock.h
  docks/transfer_docks.cpp docks/transfer_docks.h docks/bones_dock.cpp docks/bones_dock.h docks/detail_dock.cpp docks/detail_dock.h docks/tears_dock.cpp docks/tears_dock.h docks/expressions_dock.cpp docks/expressions_dock.h docks/dock_support.h document/job.h
  main_window.cpp main_window_view.cpp main_window.h)
set_target_properties(mien_widgets PROPERTIES AUTOMOC ON)
# qt_add_resources makes an object library for a static target, so no Q_INIT_RESOURCE is needed.
qt_add_resources(mien_widgets mien_shaders
  PREFIX /
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/shaders/shaded.vert ${PROJECT_SOURCE_DIR}/resources/shaders/shaded.frag
        ${PROJECT_SOURCE_DIR}/resources/shaders/flat.frag ${PROJECT_SOURCE_DIR}/resources/shaders/water.frag)
target_include_directories(mien_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mien_widgets
  PUBLIC Qt6::Widgets Qt6::OpenGLWidgets Qt6::Concurrent mien::project mien::io mien::sample mien::transfer mien::rig mien::detail mien::tears mien::anim mien::spatial
  PRIVATE Qt6::OpenGL mien_warnings)
# The application's own strings (command line, recovery prompt) are translated with the widgets'.
get_target_property(mien_widgets_sources mien_widgets SOURCES)
qt_add_translations(mien_widgets
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/mien_de.ts ${PROJECT_SOURCE_DIR}/translations/mien_zh_CN.ts
  SOURCES ${mien_widgets_sources} ${PROJECT_SOURCE_DIR}/app/gui/main.cpp
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete)
