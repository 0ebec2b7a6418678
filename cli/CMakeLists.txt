find_package(CLI11 REQUIRED)
file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cellfly ${cli_sources})
target_include_directories(cellfly PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cellfly PRIVATE cellfly::verify cellfly::core CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(cellfly PRIVATE CELLFLY_VERSION="${PROJECT_VERSION}"
                           CELLFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cellfly_program(cellfly)
# A unity build in two batches: each file spent most of its compile time generating the same
# CLI11 and nlohmann_json code, which is now generated once per batch (./scripts/demo builds
# this target alone). Names at namespace scope, anonymous namespaces included, must therefore be
# unique across the files of cli/.
set_target_properties(cellfly PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 10)
