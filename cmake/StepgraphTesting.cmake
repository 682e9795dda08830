# Helpers that register one kind of test each (after F3D's per-kind CMake helpers).
#
# stepgraph_add_gtest(NAME SOURCES... LIBS...) builds a GoogleTest program and registers its
# tests with CTest. Every test gets STEPGRAPH_MOCAP_DIR (the shared real takes) and
# STEPGRAPH_SOURCE_DIR in its environment.
function(stepgraph_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} stepgraph_test_support GTest::gtest
                                        GTest::gtest_main stepgraph_warnings)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES
      ENVIRONMENT "STEPGRAPH_MOCAP_DIR=${STEPGRAPH_MOCAP_DIR};STEPGRAPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
      LABELS "${ARG_LABELS}")
endfunction()
