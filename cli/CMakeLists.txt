# The command-line front end `stepgraph`: one file per subcommand. It links no VTK: `stepgraph
# render` runs the separate stepgraph-render (gui/render/), built beside it with the GUI layer.
file(GLOB STEPGRAPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(stepgraph ${STEPGRAPH_CLI_SOURCES})
target_link_libraries(stepgraph PRIVATE stepgraph_frontend stepgraph_pipeline stepgraph_io stepgraph_analytics
                                        stepgraph_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
if(STEPGRAPH_BUILD_GUI)
  target_compile_definitions(stepgraph PRIVATE STEPGRAPH_HAVE_RENDERER=1)
endif()
# What every start would otherwise resolve and relocate, linked in: libstdc++ and libgcc (about
# 2 ms of a 6 ms `stepgraph --version` on the project's machines) and libcrypto (SHA-256 only:
# its 400 KB of relocated data cost ~100 page faults and half of --version's 4.6 M instructions,
# though only `annotate` and an annotated `analyze` hash anything). issue 24 wants `synth`, the
# command a GUI or a script runs again and again, under 30 ms as a process. The executable loads
# no other library written in C++, so one copy of the runtime is all there is. Not under the
# sanitizers, whose runtimes expect the shared libraries.
option(STEPGRAPH_STATIC_CLI_RUNTIME
       "Link libstdc++, libgcc and (when its archive is installed) libcrypto into stepgraph" ON)
if(STEPGRAPH_STATIC_CLI_RUNTIME AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT STEPGRAPH_SANITIZE)
  target_link_options(stepgraph PRIVATE -static-libstdc++ -static-libgcc)
  get_filename_component(STEPGRAPH_OPENSSL_DIR "${OPENSSL_CRYPTO_LIBRARY}" DIRECTORY)
  if(EXISTS "${STEPGRAPH_OPENSSL_DIR}/libcrypto.a")
    # After stepgraph_io on the link line, so that its references resolve in the archive; the
    # shared libcrypto the io target names is then not needed, and --as-needed drops it.
    target_link_libraries(stepgraph PRIVATE "${STEPGRAPH_OPENSSL_DIR}/libcrypto.a" ${CMAKE_DL_LIBS})
    target_link_options(stepgraph PRIVATE -Wl,--as-needed)
  endif()
endif()
