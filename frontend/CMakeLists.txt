# stepgraph_frontend: what the command-line front ends share, `stepgraph` (cli/),
# stepgraph-render (gui/render/) and the studio's command line (gui/studio/): the command-line
# helpers and exit codes (FrontEnd.h), the progress bar (Progress.h), the analysis flags
# (AnalysisFlags.h) and the option table's CLI11 bindings (TableOptions.h). No VTK, no Qt: the
# core CLI links it, and the GUI front ends reach the CLI's conventions through it, never
# through cli/.
add_library(stepgraph_frontend STATIC src/AnalysisFlags.cpp src/TableOptions.cpp)
target_include_directories(stepgraph_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stepgraph_frontend
  PUBLIC stepgraph_io stepgraph_analytics CLI11::CLI11
  PRIVATE stepgraph_warnings)
