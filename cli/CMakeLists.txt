find_package(CLI11 REQUIRED)
file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cellfly ${cli_sources})
target_include_directories(cellfly PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cellfly PRIVATE cellfly::verify cellfly::core CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(cellfly PRIVATE CELLFLY_VERSION="${PROJECT_VERSION}"
                           CELLFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cellfly_program(cellfly)
