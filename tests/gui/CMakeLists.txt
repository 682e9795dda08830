# GUI tests (label "gui"): view unit tests (GoogleTest) and offscreen render regressions
# (cmake/StepgraphRenderTests.cmake). All of them need an X display: CI runs
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest -L gui
include(StepgraphRenderTests)

add_library(stepgraph_gui_test_support STATIC support/ImageCompare.cpp support/GuiScenes.cpp)
target_include_directories(stepgraph_gui_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(stepgraph_gui_test_support PUBLIC stepgraph_views stepgraph_io
                      stepgraph_analytics stepgraph_test_support PRIVATE stepgraph_warnings)

add_executable(stepgraph_render_check RenderCheck.cpp)
target_link_libraries(stepgraph_render_check PRIVATE stepgraph_gui_test_support stepgraph_warnings)
vtk_module_autoinit(TARGETS stepgraph_render_check MODULES ${VTK_LIBRARIES})

# Render regressions against tests/baselines/<name>.png (look at every new baseline first).
stepgraph_add_render_test(NAME bars_before SCENE bars_before SIZE 900x480)
stepgraph_add_render_test(NAME bars_after SCENE bars_after SIZE 900x480)
stepgraph_add_render_test(NAME bars_both_highlight SCENE bars_both SIZE 1200x520)
stepgraph_add_render_test(NAME bands SCENE bands SIZE 1000x560)
stepgraph_add_render_test(NAME bands_overlay SCENE bands_overlay SIZE 1000x560)
stepgraph_add_render_test(NAME bands_highlight SCENE bands_highlight SIZE 1000x560)
# 127_04 (stand > walk > run): standing start, walking, running; contacts from detectSteps.
stepgraph_add_render_test(NAME skeleton_frame_60 SCENE skeleton_frame_60 SIZE 800x500)
stepgraph_add_render_test(NAME skeleton_frame_220 SCENE skeleton_frame_220 SIZE 800x500)
stepgraph_add_render_test(NAME skeleton_frame_380 SCENE skeleton_frame_380 SIZE 800x500)
stepgraph_add_render_test(NAME skeleton_pair SCENE skeleton_pair SIZE 800x500)
stepgraph_add_render_test(NAME skeleton_aligned_pair SCENE skeleton_aligned_pair SIZE 800x500)
# The CLI end to end: the same figure through `stepgraph render skeleton`, which runs
# stepgraph-render.
stepgraph_add_render_test(NAME cli_skeleton_frame_220
  NEEDS_DATA
  COMMAND $<TARGET_FILE:stepgraph> render skeleton
          ${STEPGRAPH_DATA_DIR}/cmu_asfamc/127/127_04.amc
          --frame 220 --size 800x500 --out @OUTPUT@)

# View tests: parsing and themes (no display), charts, skeleton, export, no-display behaviour.
file(GLOB GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
# Not stepgraph_add_gtest: its ENVIRONMENT list (two variables joined by ';') splits inside
# gtest_discover_tests and swallows the LABELS, so `ctest -L gui` would not see these tests.
# TestData.cpp has the same folders compiled in as defaults, so no environment is needed.
add_executable(gui_tests ${GUI_TESTS})
target_link_libraries(gui_tests PRIVATE stepgraph_gui_test_support VTK::IOXMLParser
                      stepgraph_test_support GTest::gtest GTest::gtest_main stepgraph_warnings)
gtest_discover_tests(gui_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 120)
target_compile_definitions(gui_tests PRIVATE STEPGRAPH_CLI_PATH="$<TARGET_FILE:stepgraph>")
add_dependencies(gui_tests stepgraph stepgraph-render)
vtk_module_autoinit(TARGETS gui_tests MODULES ${VTK_LIBRARIES})
# The studio's tests (helper "studio"); guarded so this file also works before they land.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
