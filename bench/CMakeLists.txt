# Google Benchmark programs (not tests): bench/<name>.cpp -> bench_<name>.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE pum_io benchmark::benchmark benchmark::benchmark_main)
endforeach()
