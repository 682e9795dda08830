# stepgraph-studio tests (label "gui;studio"): QTest drives the real MainWindow on the shared
# real takes (../shared/mocap), and a screenshot regression compares the main window with its baseline through
# the render-test helper (cmake/StepgraphRenderTests.cmake). Both need an X display:
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir <build> -L studio
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)

add_executable(stepgraph_studio_tests StudioTest.cpp)
set_target_properties(stepgraph_studio_tests PROPERTIES AUTOMOC ON)
target_link_libraries(stepgraph_studio_tests PRIVATE stepgraph_studio Qt5::Test stepgraph_warnings)
target_compile_definitions(stepgraph_studio_tests PRIVATE
  STEPGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  STEPGRAPH_DATA_DIR="${STEPGRAPH_DATA_DIR}"
  STEPGRAPH_STUDIO_PATH="$<TARGET_FILE:stepgraph-studio>"
  STEPGRAPH_CLI_PATH="$<TARGET_FILE:stepgraph>")
# The studio's analysis export is compared with the CLI's.
add_dependencies(stepgraph_studio_tests stepgraph-studio stepgraph)
vtk_module_autoinit(TARGETS stepgraph_studio_tests MODULES ${VTK_LIBRARIES})

# One CTest entry per test function, so failures are named and tests run in parallel.
set(STUDIO_TEST_FUNCTIONS
  parsesArguments loadsSamplesAndBuildsTree selectingTransitionUpdatesChartsAndTree
  selectingTakePlaysTenFrames clickingStepSeeksPlayback speedKeysMatchSpeedBox
  cameraFollowsOrStaysFree followMenuActionTracksCheckBox
  synthesisShowsOverlayAndPlays synthesisStartsFromSelectedGraph nearestTakePlaysItsWindowAligned
  synthesisSummaryFitsThePanel
  sliderDragUpdatesPreviewLive exportsChartsTableFrameBvhAndReport badFileIsListedOthersLoad
  skippedTPoseIsHandledNotAWarning
  missingManifestEntryIsListed analysisParametersRerun loadingConfigRerunsOrReportsLine
  exportsAnalysisOutputsLikeTheCli cancelKeepsWindowResponsive
  settingsPersistLayoutAndRecentSessions noDisplayExitsWithCode2 screenshotOptionWritesPng)
foreach(fn ${STUDIO_TEST_FUNCTIONS})
  add_test(NAME studio.${fn} COMMAND stepgraph_studio_tests ${fn})
  set_tests_properties(studio.${fn} PROPERTIES
    LABELS "gui;studio"
    SKIP_RETURN_CODE 77
    TIMEOUT 240
    # All studio windows share one X server without a window manager: a window shown by a
    # parallel test takes the keyboard focus, and window shortcuts (Space plays) then miss.
    RESOURCE_LOCK studio_x_focus
    ENVIRONMENT "STEPGRAPH_SOURCE_DIR=${CMAKE_SOURCE_DIR};QT_QPA_PLATFORM=xcb")
endforeach()

# Annotation editing in the studio (drag, add, remove, exclude, undo, save, reload): its own
# program, so that StudioTest.cpp stays the main window's.
add_executable(stepgraph_annotations_studio_tests AnnotationsStudioTest.cpp)
set_target_properties(stepgraph_annotations_studio_tests PROPERTIES AUTOMOC ON)
target_link_libraries(stepgraph_annotations_studio_tests PRIVATE stepgraph_studio Qt5::Test
                      stepgraph_warnings)
target_compile_definitions(stepgraph_annotations_studio_tests PRIVATE
  STEPGRAPH_DATA_DIR="${STEPGRAPH_DATA_DIR}")
vtk_module_autoinit(TARGETS stepgraph_annotations_studio_tests MODULES ${VTK_LIBRARIES})
foreach(fn parsesAnnotationOptions dragMovesAContactEnd addSetsAContactOnTheSelectedRange
           removeDeletesTheSelectedContact excludeLeavesATakeOutOfEveryGraph
           undoAndRedoRestoreTheAnalysis saveWritesTheFileAndQuitAsksFirst
           reloadAppliesTheSavedFile)
  add_test(NAME studio.annotations.${fn} COMMAND stepgraph_annotations_studio_tests ${fn})
  set_tests_properties(studio.annotations.${fn} PROPERTIES
    LABELS "gui;studio"
    SKIP_RETURN_CODE 77
    TIMEOUT 240
    RESOURCE_LOCK studio_x_focus
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

# The main window at a fixed size: walk > run selected, take 127_04 at frame 120.
stepgraph_add_render_test(NAME studio-main
  NEEDS_DATA
  COMMAND $<TARGET_FILE:stepgraph-studio> ${STEPGRAPH_DATA_DIR}/MANIFEST.tsv
          --select walk>run --take cmu_asfamc/127/127_04.amc --frame 120 --size 1280x800
          --screenshot @OUTPUT@
  THRESHOLD 2
  LABELS studio)
# With a synthesis preview beside the nearest real take and its band overlay.
stepgraph_add_render_test(NAME studio-synthesis
  NEEDS_DATA
  COMMAND $<TARGET_FILE:stepgraph-studio> ${STEPGRAPH_DATA_DIR}/MANIFEST.tsv
          --synthesize walk>run:1.2:3.6:endpoint --beside-nearest --frame 40 --size 1280x800
          --screenshot @OUTPUT@
  THRESHOLD 2
  LABELS studio)
