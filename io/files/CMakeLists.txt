# stepgraph_files: how stepgraph writes and reads files, below every format. The one atomic
# writer (AtomicFile, writeFileSet: fsync, symlinks written through, modes kept, devices and
# FIFOs refused), the checked reader (readFileText: regular files within the size limit) and
# ParseError with its printable messages (SafeText). io builds every format on it; the views'
# exporters and the overlay reader use it without linking any format of io.
add_library(stepgraph_files src/AtomicFile.cpp src/Memory.cpp src/ParseError.cpp
                            src/SafeText.cpp)
target_include_directories(stepgraph_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stepgraph_files PUBLIC stepgraph_analytics
                                      PRIVATE nlohmann_json::nlohmann_json stepgraph_warnings)
