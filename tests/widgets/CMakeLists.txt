# Widget tests. `gl` tests need a display: scripts/test runs ctest under xvfb-run.
add_executable(widgets_test viewport/viewport_test.cpp viewport/selection_tools_test.cpp main_window_test.cpp
  workstation_test.cpp docks/landmark_dock_test.cpp docks/transfer_docks_test.cpp docks/bones_dock_test.cpp docks/detail_dock_test.cpp docks/tears_dock_test.cpp docks/expressions_dock_test.cpp document/autosave_test.cpp
  gui_kill_test.cpp real_data_test.cpp two_head_job_test.cpp random_actions_test.cpp export_dialog_test.cpp)
target_link_libraries(widgets_test PRIVATE mien_widgets mien_test_support GTest::gtest Qt6::Test mien_warnings)
target_sources(widgets_test PRIVATE qt_main.cpp)
set_target_properties(widgets_test PROPERTIES AUTOMOC ON)
target_compile_definitions(widgets_test PRIVATE MIEN_GUI="$<TARGET_FILE:mien>" MIEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(widgets_test mien)
gtest_discover_tests(widgets_test TEST_FILTER "-RealData.*:GuiSlow.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "gl" TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")
# mien itself killed at random while it saves, exports and autosaves (minutes).
gtest_discover_tests(widgets_test TEST_FILTER "GuiSlow.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "slow" TIMEOUT 900 COST 60
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")
if(MIEN_HAVE_SHARED_DATA)  # the real heads of ../shared/data
  gtest_discover_tests(widgets_test TEST_FILTER "RealData.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "real-data" TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb" COST 200)  # COST: tests/CMakeLists.txt, mien_test
endif()

# Document, commands and camera need no display: they run on the offscreen platform.
add_executable(document_test document/commands_test.cpp document/timeline_test.cpp viewport/camera_test.cpp qt_main.cpp)
target_link_libraries(document_test PRIVATE mien_widgets mien_test_support GTest::gtest Qt6::Test mien_warnings)
set_target_properties(document_test PROPERTIES AUTOMOC ON)
gtest_discover_tests(document_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit" ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# High-DPI: picking, selection tools and the brush at a device pixel ratio of 2.
add_test(NAME widgets_high_dpi COMMAND widgets_test
  --gtest_filter=MainWindow.HasTheDocksAndPicksTheVertexUnderTheCursorWithUndo:SelectTool.*:BrushSelectTool.*:LassoSelectTool.*:Viewport.WorldPerPixel*)
set_tests_properties(widgets_high_dpi PROPERTIES LABELS "gl" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=2")
