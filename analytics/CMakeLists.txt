# analytics: the domain core. Knows no file format, no VTK and no Qt.
add_library(stepgraph_analytics
  src/Skeleton.cpp
  src/Rotation.cpp
  src/Motion.cpp
  src/Kinematics.cpp
  src/Resample.cpp
  src/Mirror.cpp
  src/Units.cpp
  src/Anomalies.cpp
)
target_include_directories(stepgraph_analytics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stepgraph_analytics PUBLIC Eigen3::Eigen PRIVATE stepgraph_warnings)
target_compile_definitions(stepgraph_analytics PUBLIC STEPGRAPH_VERSION="${PROJECT_VERSION}")
