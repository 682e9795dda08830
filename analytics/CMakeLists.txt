# analytics: the domain core. Knows no file format, no VTK and no Qt.
file(GLOB STEPGRAPH_ANALYTICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stepgraph_analytics ${STEPGRAPH_ANALYTICS_SOURCES})
target_include_directories(stepgraph_analytics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stepgraph_analytics PUBLIC Eigen3::Eigen PRIVATE stepgraph_warnings)
target_compile_definitions(stepgraph_analytics PUBLIC STEPGRAPH_VERSION="${PROJECT_VERSION}")

# Every option, once (resources/options/options.json), turned into C++ at build time: the rows
# and the X-macros that bind them to their fields (tools/gen-options.py; DEVELOPERS.md, "Adding an
# option"). The generated header is private: the public API is OptionTable.h.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(STEPGRAPH_OPTIONS_JSON ${PROJECT_SOURCE_DIR}/resources/options/options.json)
set(STEPGRAPH_OPTION_ROWS ${CMAKE_CURRENT_BINARY_DIR}/generated/OptionRows.h)
add_custom_command(
  OUTPUT ${STEPGRAPH_OPTION_ROWS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/gen-options.py
          ${STEPGRAPH_OPTIONS_JSON} ${STEPGRAPH_OPTION_ROWS}
  DEPENDS ${STEPGRAPH_OPTIONS_JSON} ${PROJECT_SOURCE_DIR}/tools/gen-options.py
  COMMENT "Generating the option table from resources/options/options.json"
  VERBATIM)
target_sources(stepgraph_analytics PRIVATE ${STEPGRAPH_OPTION_ROWS})
target_include_directories(stepgraph_analytics PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
