# Offscreen render regression tests, after F3D's per-kind CMake helpers.
#
#   stepgraph_add_render_test(NAME <name>
#       SCENE <scene>                    # a built-in scene of stepgraph_render_check, or
#       COMMAND <program> <args>...      # any command; @OUTPUT@ stands for the candidate PNG
#       [SIZE WxH]                       # default 900x520 (scenes only)
#       [THRESHOLD <t>]                  # image error allowed (ImageCompare.h), default 1
#       [NEEDS_DATA]                     # reads ../shared/mocap: skipped where it is absent,
#                                        # failed there when STEPGRAPH_REQUIRE_DATA=1 (CI)
#       [LABELS <label>...])             # added to "gui;render"
#
# Each test renders offscreen to <build>/Testing/Temporary/<name>.png and compares it with
# tests/baselines/<name>.png (vtkImageDifference, see tests/gui/support/ImageCompare.h). A
# missing baseline writes the candidate and fails with the command that accepts it; with
# STEPGRAPH_ACCEPT_BASELINES=1 in the environment the candidate becomes the baseline. A failed
# comparison writes <name>.diff.png next to the candidate. The tests need an X display:
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir <build> -L gui
#
# This file doubles as the script that runs COMMAND tests (cmake -P, see the bottom).

if(NOT CMAKE_SCRIPT_MODE_FILE)
  set(STEPGRAPH_RENDER_TESTS_SCRIPT ${CMAKE_CURRENT_LIST_FILE})

  function(stepgraph_add_render_test)
    cmake_parse_arguments(ARG "NEEDS_DATA" "NAME;SCENE;SIZE;THRESHOLD" "COMMAND;LABELS" ${ARGN})
    if(NOT ARG_NAME)
      message(FATAL_ERROR "stepgraph_add_render_test: NAME is required")
    endif()
    if((ARG_SCENE AND ARG_COMMAND) OR (NOT ARG_SCENE AND NOT ARG_COMMAND))
      message(FATAL_ERROR "stepgraph_add_render_test(${ARG_NAME}): give SCENE or COMMAND")
    endif()
    if(NOT ARG_SIZE)
      set(ARG_SIZE 900x520)
    endif()
    if(NOT ARG_THRESHOLD)
      set(ARG_THRESHOLD 1)
    endif()
    set(candidate ${CMAKE_BINARY_DIR}/Testing/Temporary/${ARG_NAME}.png)
    set(baseline ${CMAKE_SOURCE_DIR}/tests/baselines/${ARG_NAME}.png)
    if(ARG_SCENE)
      add_test(NAME render.${ARG_NAME}
               COMMAND stepgraph_render_check --scene ${ARG_SCENE} --out ${candidate}
                       --size ${ARG_SIZE} --baseline ${baseline} --threshold ${ARG_THRESHOLD})
    else()
      # Lists cannot cross -D intact; join the command with a separator no argument contains.
      string(REPLACE ";" "<|>" joined "${ARG_COMMAND}")
      set(data_check "")
      if(ARG_NEEDS_DATA)
        set(data_check "-DDATA_MANIFEST=${STEPGRAPH_DATA_DIR}/MANIFEST.tsv")
      endif()
      add_test(NAME render.${ARG_NAME}
               COMMAND ${CMAKE_COMMAND} "-DRENDER_COMMAND=${joined}" -DCANDIDATE=${candidate}
                       ${data_check}
                       -DBASELINE=${baseline} -DTHRESHOLD=${ARG_THRESHOLD}
                       -DCHECK=$<TARGET_FILE:stepgraph_render_check>
                       -P ${STEPGRAPH_RENDER_TESTS_SCRIPT})
    endif()
    set_tests_properties(render.${ARG_NAME} PROPERTIES
      LABELS "gui;render;${ARG_LABELS}"
      SKIP_RETURN_CODE 77
      SKIP_REGULAR_EXPRESSION "STEPGRAPH_SKIP: "
      ENVIRONMENT "STEPGRAPH_DATA=${STEPGRAPH_DATA_DIR};STEPGRAPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
      TIMEOUT 120)
  endfunction()
  return()
endif()

# Script mode: run the command under test, then compare what it wrote.
if(DATA_MANIFEST AND NOT EXISTS "${DATA_MANIFEST}")
  set(why "the shared real takes are missing: no ${DATA_MANIFEST} (set STEPGRAPH_DATA=DIR to the folder of ../shared/mocap and reconfigure)")
  if("$ENV{STEPGRAPH_REQUIRE_DATA}" AND NOT "$ENV{STEPGRAPH_REQUIRE_DATA}" STREQUAL "0")
    message(FATAL_ERROR "${why}; STEPGRAPH_REQUIRE_DATA is set, so this is a failure")
  endif()
  message("STEPGRAPH_SKIP: ${why}")
  return()
endif()
string(REPLACE "<|>" ";" command "${RENDER_COMMAND}")
string(REPLACE "@OUTPUT@" "${CANDIDATE}" command "${command}")
file(REMOVE "${CANDIDATE}")
get_filename_component(folder "${CANDIDATE}" DIRECTORY)
file(MAKE_DIRECTORY "${folder}")
execute_process(COMMAND ${command} RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the command under test failed (${result}): ${command}")
endif()
execute_process(COMMAND ${CHECK} --compare ${CANDIDATE} --baseline ${BASELINE}
                        --threshold ${THRESHOLD}
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "image comparison failed")
endif()
