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
