# stepgraph-render: `stepgraph render` (bars, bands, skeleton) through the VTK views. A separate
# executable so that the core CLI links no VTK; `stepgraph render` execs it.
add_executable(stepgraph-render main.cpp RenderCommand.cpp)
# Beside `stepgraph`, where `stepgraph render` looks for it (cli/RenderLauncher.cpp).
set_target_properties(stepgraph-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/cli)
# stepgraph_frontend: the descriptions, exit codes, checks and flags it shares with `stepgraph`.
target_link_libraries(stepgraph-render PRIVATE stepgraph_frontend stepgraph_views
                                               stepgraph_pipeline stepgraph_io stepgraph_analytics
                                               CLI11::CLI11 stepgraph_warnings)
vtk_module_autoinit(TARGETS stepgraph-render MODULES ${VTK_LIBRARIES})
