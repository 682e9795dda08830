# Helpers that register one kind of test each (after F3D's per-kind CMake helpers).
#
# stepgraph_add_gtest(NAME SOURCES... LIBS... LABELS...) builds a GoogleTest program and
# registers each of its tests with CTest under the labels. Where the shared real takes and the
# source tree are is compiled into stepgraph_test_support (STEPGRAPH_DATA and
# STEPGRAPH_SOURCE_DIR in the environment override it), so no ENVIRONMENT property is set: a
# list-valued ENVIRONMENT inside gtest_discover_tests' PROPERTIES splits on ';' and swallows
# the properties after it (the LABELS were lost that way).
function(stepgraph_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} stepgraph_test_support GTest::gtest
                                        GTest::gtest_main stepgraph_warnings)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
