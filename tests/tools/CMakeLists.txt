# The developer tools: ./dev fetch-samples (tools/fetch-samples.py) against local file://
# mirrors, ending with `stepgraph analyze` of the manifest it writes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(TARGET stepgraph)
  stepgraph_add_test(NAME tools.fetch-samples KIND command LABELS tools TIMEOUT 300
                     COMMAND ${CMAKE_SOURCE_DIR}/tests/tools/fetch-samples-test.sh
                             $<TARGET_FILE:stepgraph>)
endif()
# tools/gen-options.py (the option table generated at build time) refuses a bad row by its key.
stepgraph_add_test(NAME tools.gen-options KIND command LABELS tools TIMEOUT 60
                   COMMAND ${CMAKE_SOURCE_DIR}/tests/tools/gen-options-test.sh)
# tools/scale-curve.sh and tools/plot-scale-curve.py (the performance doc's scale curve) on a
# three-take manifest repeated 1 and 3 times: takes and clips.bin grow threefold, the figure
# holds every run. Nothing timed.
if(TARGET stepgraph)
  stepgraph_add_test(NAME tools.scale-curve KIND command LABELS tools TIMEOUT 300
                     COMMAND ${CMAKE_SOURCE_DIR}/tests/tools/scale-curve-test.sh
                             ${CMAKE_BINARY_DIR})
endif()
