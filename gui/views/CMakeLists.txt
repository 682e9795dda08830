find_package(X11 REQUIRED)
# cairo draws the chart figures (PNG, PDF with embedded fonts); Debian's VTK links it already,
# libcairo2-dev brings its headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# fontconfig (a dependency of cairo) finds the font files the 3D views' VTK text draws from.
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
file(GLOB STEPGRAPH_VIEWS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stepgraph_views ${STEPGRAPH_VIEWS_SOURCES})
target_include_directories(stepgraph_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The views draw the analytics model; they read no file format of io (the synthesis overlay
# parses its report JSON itself). Their files go through stepgraph_files, the one atomic writer
# and checked reader (io/files/). Cairo draws the print figures (PNG and PDF with fonts
# embedded).
target_link_libraries(stepgraph_views PUBLIC stepgraph_analytics stepgraph_files ${VTK_LIBRARIES}
                      X11::X11 PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO PkgConfig::FONTCONFIG
                      stepgraph_warnings)
vtk_module_autoinit(TARGETS stepgraph_views MODULES ${VTK_LIBRARIES})
