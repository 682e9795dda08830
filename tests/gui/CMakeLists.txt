# GUI tests (label "gui"): view unit tests (GoogleTest) and offscreen render regressions
# (KIND render, cmake/StepgraphTesting.cmake). All of them need an X display: CI runs
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest -L gui
add_library(stepgraph_gui_test_support STATIC support/ImageCompare.cpp support/GuiScenes.cpp)
target_include_directories(stepgraph_gui_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(stepgraph_gui_test_support PUBLIC stepgraph_views stepgraph_pipeline stepgraph_io
                      stepgraph_analytics stepgraph_test_support PRIVATE stepgraph_warnings)

add_executable(stepgraph_render_check RenderCheck.cpp)
target_link_libraries(stepgraph_render_check PRIVATE stepgraph_gui_test_support stepgraph_warnings)
vtk_module_autoinit(TARGETS stepgraph_render_check MODULES ${VTK_LIBRARIES})

# Render regressions against tests/baselines/<name>.png (look at every new baseline first).
stepgraph_add_test(NAME bars_before KIND render SCENE bars_before SIZE 900x480)
stepgraph_add_test(NAME bars_after KIND render SCENE bars_after SIZE 900x480)
stepgraph_add_test(NAME bars_both_highlight KIND render SCENE bars_both SIZE 1200x520)
stepgraph_add_test(NAME bands KIND render SCENE bands SIZE 1000x560)
stepgraph_add_test(NAME bands_overlay KIND render SCENE bands_overlay SIZE 1000x560)
stepgraph_add_test(NAME bands_highlight KIND render SCENE bands_highlight SIZE 1000x560)
# 127_04 (stand > walk > run): standing start, walking, running; contacts from detectSteps.
stepgraph_add_test(NAME skeleton_frame_60 KIND render SCENE skeleton_frame_60 SIZE 800x500)
stepgraph_add_test(NAME skeleton_frame_220 KIND render SCENE skeleton_frame_220 SIZE 800x500)
stepgraph_add_test(NAME skeleton_frame_380 KIND render SCENE skeleton_frame_380 SIZE 800x500)
stepgraph_add_test(NAME skeleton_pair KIND render SCENE skeleton_pair SIZE 800x500)
stepgraph_add_test(NAME skeleton_aligned_pair KIND render SCENE skeleton_aligned_pair SIZE 800x500)
# The CLI end to end: the moment of skeleton_frame_220 (1.833 s) through `stepgraph render
# skeleton`, which runs stepgraph-render and counts frames as the studio does (analysis frames,
# 60 per second: frame 110), on the take prepared and detected as the analysis does.
stepgraph_add_test(NAME cli_skeleton_frame_110 KIND render
  NEEDS_DATA
  COMMAND $<TARGET_FILE:stepgraph> render skeleton
          ${STEPGRAPH_DATA_DIR}/cmu_asfamc/127/127_04.amc
          --frame 110 --size 800x500 --out @OUTPUT@)

# View tests: parsing and themes (no display), charts, skeleton, export, no-display behaviour.
# Some run `stepgraph render`, hence stepgraph-render.
file(GLOB GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
stepgraph_add_test(NAME gui_tests KIND gtest SOURCES ${GUI_TESTS}
                   LIBS stepgraph_gui_test_support VTK::IOXMLParser
                   LABELS gui TIMEOUT 120)
target_compile_definitions(gui_tests PRIVATE STEPGRAPH_CLI_PATH="$<TARGET_FILE:stepgraph>")
add_dependencies(gui_tests stepgraph stepgraph-render)
vtk_module_autoinit(TARGETS gui_tests MODULES ${VTK_LIBRARIES})
# The studio's tests (helper "studio"); guarded so this file also works before they land.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
