# stepgraph-studio tests (label "gui;studio"): QTest drives the real MainWindow on the shared
# real takes (../shared/mocap), and screenshot regressions compare the main window with its
# baselines (KIND render). All of them show windows on the X display, so all take the window
# lock (cmake/StepgraphTesting.cmake):
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir <build> -L studio
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)

# One CTest entry per test function (studio.<function>), so failures are named.
stepgraph_add_test(NAME stepgraph_studio_tests KIND qtest TEST_PREFIX studio.
                   SOURCES StudioTest.cpp LIBS stepgraph_studio
                   LABELS gui studio TIMEOUT 240)
target_compile_definitions(stepgraph_studio_tests PRIVATE
  STEPGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  STEPGRAPH_BINARY_DIR="${CMAKE_BINARY_DIR}"
  STEPGRAPH_DATA_DIR="${STEPGRAPH_DATA_DIR}"
  STEPGRAPH_STUDIO_PATH="$<TARGET_FILE:stepgraph-studio>"
  STEPGRAPH_CLI_PATH="$<TARGET_FILE:stepgraph>")
# The studio's analysis export is compared with the CLI's.
add_dependencies(stepgraph_studio_tests stepgraph-studio stepgraph)
vtk_module_autoinit(TARGETS stepgraph_studio_tests MODULES ${VTK_LIBRARIES})

# Annotation editing in the studio (drag, add, remove, exclude, undo, save, reload): its own
# program, so that StudioTest.cpp stays the main window's.
stepgraph_add_test(NAME stepgraph_annotations_studio_tests KIND qtest
                   TEST_PREFIX studio.annotations.
                   SOURCES AnnotationsStudioTest.cpp LIBS stepgraph_studio
                   LABELS gui studio TIMEOUT 240)
target_compile_definitions(stepgraph_annotations_studio_tests PRIVATE
  STEPGRAPH_DATA_DIR="${STEPGRAPH_DATA_DIR}")
vtk_module_autoinit(TARGETS stepgraph_annotations_studio_tests MODULES ${VTK_LIBRARIES})

# Lab captures (C3D marker takes of ../shared/c3d) in the studio: markers drawn, lab event
# ticks and keys, the contact editor on a marker take, sessions per participant.
stepgraph_add_test(NAME stepgraph_marker_studio_tests KIND qtest
                   TEST_PREFIX studio.markers.
                   SOURCES MarkerStudioTest.cpp LIBS stepgraph_studio
                   LABELS gui studio TIMEOUT 240)
vtk_module_autoinit(TARGETS stepgraph_marker_studio_tests MODULES ${VTK_LIBRARIES})

# The main window at a fixed size: walk > run selected, take 127_04 at frame 120.
stepgraph_add_test(NAME studio-main KIND render
  NEEDS_DATA OPENS_WINDOW
  COMMAND $<TARGET_FILE:stepgraph-studio> ${STEPGRAPH_DATA_DIR}/MANIFEST.tsv
          --select walk>run --take cmu_asfamc/127/127_04.amc --frame 120 --size 1280x800
          --screenshot @OUTPUT@
  THRESHOLD 2
  LABELS studio)
# With a synthesis preview beside the nearest real take and its band overlay.
stepgraph_add_test(NAME studio-synthesis KIND render
  NEEDS_DATA OPENS_WINDOW
  COMMAND $<TARGET_FILE:stepgraph-studio> ${STEPGRAPH_DATA_DIR}/MANIFEST.tsv
          --synthesize walk>run:1.2:3.6:endpoint --beside-nearest --frame 40 --size 1280x800
          --screenshot @OUTPUT@
  THRESHOLD 2
  LABELS studio)

# Every studio screenshot in the docs is what its documented command draws today (the command
# is read from the doc itself). Regenerate them with the same script and --update.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
stepgraph_add_test(NAME docs.studio-screenshots-match-their-commands KIND command
  OPENS_WINDOW NEEDS_DATA LABELS gui studio docs TIMEOUT 600
  COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/docs/check-doc-screenshots.py
          --docs ${CMAKE_SOURCE_DIR}/docs/user-guide.md
          --studio $<TARGET_FILE:stepgraph-studio>
          --compare $<TARGET_FILE:stepgraph_render_check>
          --data ${STEPGRAPH_DATA_DIR} --source ${CMAKE_SOURCE_DIR}
          --scratch ${CMAKE_BINARY_DIR}/Testing/Temporary/docs-screenshots --threshold 2)
