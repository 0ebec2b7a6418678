# Each examples/programs/*.cpp is a small program on the library API, built with the project
# so that it keeps compiling.
file(GLOB example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.cpp)
foreach(source ${example_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE cellfly::verify)
  target_compile_definitions(${name} PRIVATE CELLFLY_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  cellfly_program(${name})
endforeach()
