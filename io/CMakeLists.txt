# io: file formats to and from the analytics model.
add_library(stepgraph_io
  src/placeholder.cpp
)
target_include_directories(stepgraph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stepgraph_io PUBLIC stepgraph_analytics PRIVATE stepgraph_warnings nlohmann_json::nlohmann_json)
