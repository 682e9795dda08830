# io: file formats to and from the analytics model, on stepgraph_files (files/: the atomic
# writer, the checked reader, ParseError).
add_subdirectory(files)
file(GLOB STEPGRAPH_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stepgraph_io ${STEPGRAPH_IO_SOURCES})
target_include_directories(stepgraph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stepgraph_io PUBLIC stepgraph_files stepgraph_analytics
                                          nlohmann_json::nlohmann_json
                                   PRIVATE stepgraph_warnings OpenSSL::Crypto)
