# Benchmarks: built with the project, run by hand or by scripts/bench, never by ctest.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cellfly::verify cellfly::core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE CELLFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
