# stepgraph-studio: the Qt application. Everything but main() lives in a static library so the
# QTest suite (tests/gui/studio) drives the very same MainWindow the executable shows. Its command
# line is CLI11 through stepgraph_frontend, as `stepgraph render`'s: the flags they share are
# the option table's rows (StudioArgs.cpp).
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Concurrent)

file(GLOB STEPGRAPH_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h)
add_library(stepgraph_studio STATIC ${STEPGRAPH_STUDIO_SOURCES})
set_target_properties(stepgraph_studio PROPERTIES AUTOMOC ON)
target_include_directories(stepgraph_studio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(stepgraph_studio
  PUBLIC Qt5::Widgets Qt5::Concurrent stepgraph_views stepgraph_frontend stepgraph_pipeline stepgraph_io
         stepgraph_analytics
  PRIVATE stepgraph_warnings)
vtk_module_autoinit(TARGETS stepgraph_studio MODULES ${VTK_LIBRARIES})
# Help > User Guide opens docs/user-guide.md of this source tree (or one installed beside the
# executable in ../share/doc/stepgraph).
target_compile_definitions(stepgraph_studio PRIVATE
  STEPGRAPH_SOURCE_DOCS_DIR="${CMAKE_SOURCE_DIR}/docs")

add_executable(stepgraph-studio main.cpp)
target_link_libraries(stepgraph-studio PRIVATE stepgraph_studio stepgraph_warnings)
vtk_module_autoinit(TARGETS stepgraph-studio MODULES ${VTK_LIBRARIES})
