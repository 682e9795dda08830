# Google Benchmark programs: one executable per bench/*.cpp (speed targets live here, never in
# timed unit tests). Each gets STEPGRAPH_DATA (the shared real takes) and
# STEPGRAPH_SOURCE_DIR as compile-time defaults; the environment variables of the same names
# override them at run time.
file(GLOB STEPGRAPH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${STEPGRAPH_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE benchmark::benchmark stepgraph_pipeline stepgraph_io stepgraph_analytics
                                        stepgraph_warnings)
  target_compile_definitions(${name} PRIVATE
    STEPGRAPH_DEFAULT_MOCAP_DIR="${STEPGRAPH_DATA_DIR}"
    STEPGRAPH_DEFAULT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # The whole-process benchmarks (bench/ProcessRun.h) run the `stepgraph` built here.
  target_compile_definitions(${name} PRIVATE STEPGRAPH_DEFAULT_CLI="$<TARGET_FILE:stepgraph>")
  add_dependencies(${name} stepgraph)
endforeach()

# The ceiling of the BVH parse: fast_float's from_chars over the same numbers (Debian
# libfast-float-dev, header-only).
find_path(STEPGRAPH_FAST_FLOAT_INCLUDE fast_float/fast_float.h)
if(STEPGRAPH_FAST_FLOAT_INCLUDE)
  target_include_directories(bench_bvh_parse SYSTEM PRIVATE ${STEPGRAPH_FAST_FLOAT_INCLUDE})
  target_compile_definitions(bench_bvh_parse PRIVATE STEPGRAPH_HAVE_FAST_FLOAT=1)
endif()

# --- bench_render (owner: helper "views"): needs the VTK views and a display (xvfb-run). ---
if(TARGET stepgraph_views AND TARGET bench_render)
  target_link_libraries(bench_render PRIVATE stepgraph_views)
  vtk_module_autoinit(TARGETS bench_render MODULES ${VTK_LIBRARIES})
elseif(TARGET bench_render)
  # Built without the GUI layer: nothing to render.
  set_target_properties(bench_render PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
