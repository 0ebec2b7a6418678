# libFuzzer targets (docs/fuzzing.md). Configured only with -DCELLFLY_FUZZ=ON and clang;
# scripts/fuzz builds them into build-fuzz/ and runs each for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CELLFLY_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# Coverage feedback from the code under test, not only from the fuzz entry points.
foreach(lib cellfly_geometry cellfly_core)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

function(cellfly_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE cellfly::core nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                         -fno-omit-frame-pointer -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  cellfly_warnings(${name})
endfunction()

cellfly_fuzz_target(fuzz_scenario_loader)
cellfly_fuzz_target(fuzz_paper_planner)
cellfly_fuzz_target(fuzz_global_planner)
