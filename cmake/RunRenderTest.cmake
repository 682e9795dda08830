# Runs one COMMAND render test (stepgraph_add_test KIND render, cmake/StepgraphTesting.cmake):
#   cmake -DRENDER_COMMAND=<program<|>args...> -DCANDIDATE=<png> -DBASELINE=<png>
#         -DTHRESHOLD=<t> -DCHECK=<stepgraph_render_check> [-DDATA_MANIFEST=<MANIFEST.tsv>]
#         -P RunRenderTest.cmake
# runs the command under test (@OUTPUT@ in it stands for CANDIDATE), then compares what it
# wrote with the baseline. With DATA_MANIFEST (NEEDS_DATA) and no such file it skips
# ("STEPGRAPH_SKIP: "), or fails where STEPGRAPH_REQUIRE_DATA is set (CI).
if(DATA_MANIFEST AND NOT EXISTS "${DATA_MANIFEST}")
  set(why "the shared real takes are missing: no ${DATA_MANIFEST} (set STEPGRAPH_DATA=DIR to the folder of ../shared/mocap and reconfigure)")
  # Any value but empty or 0 requires the data, as in tests/support/TestData.cpp.
  set(required "$ENV{STEPGRAPH_REQUIRE_DATA}")
  if(NOT required STREQUAL "" AND NOT required STREQUAL "0")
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
