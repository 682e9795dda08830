# The command-line front end `stepgraph`: one file per subcommand. It links no VTK: `stepgraph
# render` runs the separate stepgraph-render (gui/render/), built beside it with the GUI layer.
file(GLOB STEPGRAPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(stepgraph ${STEPGRAPH_CLI_SOURCES})
target_link_libraries(stepgraph PRIVATE stepgraph_frontend stepgraph_pipeline stepgraph_io stepgraph_analytics
                                        stepgraph_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
if(STEPGRAPH_BUILD_GUI)
  target_compile_definitions(stepgraph PRIVATE STEPGRAPH_HAVE_RENDERER=1)
endif()
