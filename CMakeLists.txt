cmake_minimum_required(VERSION 3.20)
# C is required as well as CXX: Debian's VTK config resolves MPI::MPI_C.
project(stepgraph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STEPGRAPH_BUILD_GUI "Build the VTK views and the Qt studio" ON)
option(STEPGRAPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STEPGRAPH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(STEPGRAPH_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(STEPGRAPH_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(STEPGRAPH_WERROR "Turn our own targets' warnings into errors (CI's build)" OFF)
set(STEPGRAPH_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/mocap" CACHE PATH
    "Folder of the shared real takes (MANIFEST.tsv); tests skip where it is absent")

# Warnings on for our own targets only (VTK and Qt headers are system includes).
add_library(stepgraph_warnings INTERFACE)
target_compile_options(stepgraph_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -Wno-unknown-pragmas)
if(STEPGRAPH_WERROR)
  # GCC 12's -Wmaybe-uninitialized reports std::string members of braced temporaries at -O2
  # (GCC bug 105562 and kin): still shown, never fatal.
  target_compile_options(stepgraph_warnings INTERFACE -Werror
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-error=maybe-uninitialized>)
endif()
if(STEPGRAPH_SANITIZE)
  # No recovery: an undefined-behaviour report fails the program (and its test), as ASan's do.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# libcrypto for SHA-256 only (io/Sha256.h: the annotations file's hash in the provenance).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

if(STEPGRAPH_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test)
  find_package(VTK 9 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor ChartsCore ViewsContext2D RenderingCore
    RenderingOpenGL2 RenderingFreeType RenderingContextOpenGL2 RenderingAnnotation
    RenderingLabel InteractionStyle IOImage IOExport IOExportGL2PS IOExportPDF
    FiltersSources FiltersCore FiltersGeneral ImagingCore GUISupportQt)
  message(STATUS "stepgraph: VTK ${VTK_VERSION}, Qt ${Qt5_VERSION}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")

# Layers, with one-way dependencies: analytics <- io <- pipeline <- frontend <- cli and the
# renderer (gui/render); pipeline <- studio; analytics <- views <- studio and the renderer,
# which the core CLI runs for `stepgraph render`: the CLI links no VTK (docs/architecture.md;
# tools/check-layers.sh, the test layers.includes, checks the includes follow them).
add_subdirectory(analytics)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(frontend)
if(STEPGRAPH_BUILD_GUI)
  add_subdirectory(gui)
endif()
add_subdirectory(cli)

if(STEPGRAPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(StepgraphTesting)
  add_subdirectory(tests)
endif()
if(STEPGRAPH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(STEPGRAPH_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
