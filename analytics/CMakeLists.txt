# analytics: the domain core. Knows no file format, no VTK and no Qt.
file(GLOB STEPGRAPH_ANALYTICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stepgraph_analytics ${STEPGRAPH_ANALYTICS_SOURCES})
target_include_directories(stepgraph_analytics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stepgraph_analytics PUBLIC Eigen3::Eigen PRIVATE stepgraph_warnings)
target_compile_definitions(stepgraph_analytics PUBLIC STEPGRAPH_VERSION="${PROJECT_VERSION}")
