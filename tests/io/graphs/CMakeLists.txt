# Tests of the analysis io (manifests, lookup-table JSON, CSV/report outputs) and of
# `stepgraph analyze` end to end (helper "graphs").
file(GLOB GRAPHS_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stepgraph_add_test(NAME graphs_io_tests KIND gtest SOURCES ${GRAPHS_IO_TESTS}
                   LIBS stepgraph_io stepgraph_analytics LABELS io)

# The CLI test runs the real executable, so it is its own program that depends on it.
file(GLOB GRAPHS_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(TARGET stepgraph AND GRAPHS_CLI_TESTS)
  stepgraph_add_test(NAME graphs_cli_tests KIND gtest SOURCES ${GRAPHS_CLI_TESTS}
                     LIBS stepgraph_io stepgraph_analytics LABELS cli)
  add_dependencies(graphs_cli_tests stepgraph)
  target_compile_definitions(graphs_cli_tests PRIVATE
    STEPGRAPH_CLI_PATH="$<TARGET_FILE:stepgraph>")
endif()
