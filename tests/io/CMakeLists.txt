# Tests of the motion readers and writer (helper "io"); other io areas live in subfolders.
file(GLOB IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stepgraph_add_test(NAME io_tests KIND gtest SOURCES ${IO_TESTS}
                   LIBS stepgraph_io stepgraph_analytics LABELS io)
# FastMathTest checks the readers' internal numeric kernels (io/src/FastMath.h).
target_include_directories(io_tests PRIVATE ${CMAKE_SOURCE_DIR}/io/src)

add_subdirectory(graphs)
add_subdirectory(flush)
