# libFuzzer targets for the readers of untrusted files (configure with clang-14 and
# -DSTEPGRAPH_BUILD_FUZZ=ON; tests/fuzz/run-fuzzers.sh does it all in a separate build dir).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STEPGRAPH_BUILD_FUZZ needs clang (libFuzzer), e.g. "
                      "-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
endif()

# The libraries under test get coverage instrumentation and the sanitizers; the fuzz
# executables also link libFuzzer's driver.
set(STEPGRAPH_FUZZ_SANITIZERS address,undefined)
foreach(lib stepgraph_analytics stepgraph_files stepgraph_io)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,${STEPGRAPH_FUZZ_SANITIZERS}
                                        -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # Checksums are skipped so that the fuzzer reaches the decoders behind them.
  target_compile_definitions(${lib} PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endforeach()

file(GLOB STEPGRAPH_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${STEPGRAPH_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE stepgraph_io stepgraph_analytics stepgraph_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${STEPGRAPH_FUZZ_SANITIZERS}
                                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${STEPGRAPH_FUZZ_SANITIZERS})
endforeach()
# fuzz_lookup also compares the readers' internal fast JSON parser with nlohmann's.
target_include_directories(fuzz_lookup PRIVATE ${CMAKE_SOURCE_DIR}/io/src)
