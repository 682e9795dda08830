# End-to-end tests of the `stepgraph` executable: every *.cpp here joins cli_tests, which runs
# the real binary (its path: STEPGRAPH_CLI_PATH; helpers in tests/support/CliRun.h).
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CLI_TESTS AND TARGET stepgraph)
  stepgraph_add_test(NAME cli_tests KIND gtest SOURCES ${CLI_TESTS}
                     LIBS stepgraph_io stepgraph_analytics nlohmann_json::nlohmann_json
                     LABELS cli)
  add_dependencies(cli_tests stepgraph)
  # `stepgraph render` runs the renderer where the build has one (RenderLauncherTest).
  if(TARGET stepgraph-render)
    add_dependencies(cli_tests stepgraph-render)
    target_compile_definitions(cli_tests PRIVATE STEPGRAPH_HAVE_RENDERER=1)
  endif()
  target_compile_definitions(cli_tests PRIVATE STEPGRAPH_CLI_PATH="$<TARGET_FILE:stepgraph>")
endif()
# Every command on every file of the hostile-input corpus (docs/reliability.md): about 1,600
# runs, 5 min alone on 2 cores and 18 min beside three other builds; each run has its own 10 s
# bound, so the test's timeout only catches the script itself hanging.
if(TARGET stepgraph)
  stepgraph_add_test(NAME hostile.corpus KIND command LABELS cli hostile TIMEOUT 2400
                     COMMAND ${CMAKE_SOURCE_DIR}/tests/hostile/run-hostile.sh
                             $<TARGET_FILE:stepgraph>)
  # kill -9 during analyze and synth during rewrites: never a mixed set (docs/reliability.md).
  stepgraph_add_test(NAME hostile.crash-consistency KIND command LABELS cli hostile TIMEOUT 600
                     COMMAND ${CMAKE_SOURCE_DIR}/tests/hostile/crash-consistency.sh
                             $<TARGET_FILE:stepgraph> 30 60)
endif()

# The counts and the synthesis docs/user-guide.md quotes about the shared takes are the data's
# (issue 23: they went stale while the screenshots were checked).
if(TARGET stepgraph)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  stepgraph_add_test(NAME docs.guide-numbers-match-the-data KIND command NEEDS_DATA
    LABELS cli docs TIMEOUT 300
    COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/docs/check-guide-numbers.py
            --stepgraph $<TARGET_FILE:stepgraph> --data ${STEPGRAPH_DATA_DIR}
            --guide ${CMAKE_SOURCE_DIR}/docs/user-guide.md
            --scratch ${CMAKE_BINARY_DIR}/Testing/Temporary/guide-numbers)
endif()
