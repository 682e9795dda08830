find_package(X11 REQUIRED)
file(GLOB STEPGRAPH_VIEWS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stepgraph_views ${STEPGRAPH_VIEWS_SOURCES})
target_include_directories(stepgraph_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The views draw the analytics model; they read no file format of io (the synthesis overlay
# parses its report JSON itself).
target_link_libraries(stepgraph_views PUBLIC stepgraph_analytics ${VTK_LIBRARIES} X11::X11
                      PRIVATE nlohmann_json::nlohmann_json stepgraph_warnings)
vtk_module_autoinit(TARGETS stepgraph_views MODULES ${VTK_LIBRARIES})
