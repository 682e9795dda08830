# Tests of the pipeline: datasets loaded and analysed on the shared real takes, the clip
# database, synthesis and the evaluation from real tables.
file(GLOB PIPELINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stepgraph_add_test(NAME pipeline_tests KIND gtest SOURCES ${PIPELINE_TESTS}
                   LIBS stepgraph_pipeline stepgraph_io stepgraph_analytics LABELS pipeline)
