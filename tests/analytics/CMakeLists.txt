stepgraph_add_gtest(analytics_tests
  SOURCES
    RotationTest.cpp
    KinematicsTest.cpp
    ResampleMirrorTest.cpp
  LIBS stepgraph_analytics
  LABELS analytics)
