# Test support: locating the shared real takes (../shared/mocap) and the source tree, and
# listing the takes of its manifest through the product's own parser (io::parseManifest).
add_library(stepgraph_test_support STATIC support/TestData.cpp support/WildBvh.cpp)
target_include_directories(stepgraph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(stepgraph_test_support PUBLIC GTest::gtest Eigen3::Eigen
                      PRIVATE stepgraph_io stepgraph_warnings)
target_compile_definitions(stepgraph_test_support PRIVATE
  STEPGRAPH_DEFAULT_MOCAP_DIR="${STEPGRAPH_DATA_DIR}"
  STEPGRAPH_DEFAULT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The layers depend one way (docs/architecture.md): every include checked, and the renderer's
# include path (no cli/ on it).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
stepgraph_add_test(NAME layers.includes KIND command LABELS docs
                   COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check-layers.py
                           ${CMAKE_SOURCE_DIR})

add_subdirectory(analytics)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(cli)
add_subdirectory(tools)
if(STEPGRAPH_BUILD_GUI)
  add_subdirectory(gui)
endif()
# tests-<label>: build one label's test programs alone (./dev sanitize builds tests-io and
# tests-analytics).
stepgraph_add_test_program_targets()
