# pipeline: loading plus analysis (datasets on all cores), the baked clip database and the clip
# providers synthesis reads. Between io (formats) and the front ends (cli, studio).
file(GLOB STEPGRAPH_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stepgraph_pipeline ${STEPGRAPH_PIPELINE_SOURCES})
target_include_directories(stepgraph_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stepgraph_pipeline PUBLIC stepgraph_io stepgraph_analytics
                                         PRIVATE stepgraph_warnings)
