# The command-line front end `stepgraph`.
add_executable(stepgraph main.cpp)
target_link_libraries(stepgraph PRIVATE stepgraph_io stepgraph_analytics stepgraph_warnings
                                        CLI11::CLI11 nlohmann_json::nlohmann_json)
