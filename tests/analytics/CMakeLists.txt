# One test program per area; each globs its folder so areas can grow independently.
file(GLOB MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stepgraph_add_test(NAME analytics_tests KIND gtest SOURCES ${MODEL_TESTS} LIBS stepgraph_analytics
                   LABELS analytics)
foreach(area steps synthesis graphs)
  file(GLOB AREA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(AREA_TESTS)
    stepgraph_add_test(NAME ${area}_tests KIND gtest SOURCES ${AREA_TESTS}
                       LIBS stepgraph_analytics stepgraph_io LABELS analytics)
  endif()
endforeach()
