# A project outside cellfly that uses its installed CMake package (tests/package/package_test.cmake
# configures it with -DCMAKE_PREFIX_PATH=<install prefix>).
cmake_minimum_required(VERSION 3.22)
project(cellfly_consumer LANGUAGES CXX)

find_package(cellfly 0.1 REQUIRED)

# main.cpp compiled once, linked twice: against cellfly::core alone, and against cellfly::verify,
# whose static library brings Ipopt and NLopt to the link line.
add_library(consumer_main OBJECT main.cpp)
target_link_libraries(consumer_main PRIVATE cellfly::core)
add_executable(consumer_core $<TARGET_OBJECTS:consumer_main>)
target_link_libraries(consumer_core PRIVATE cellfly::core)
add_executable(consumer_verify $<TARGET_OBJECTS:consumer_main>)
target_link_libraries(consumer_verify PRIVATE cellfly::verify)
