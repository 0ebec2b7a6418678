find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# One test executable per library folder: tests/<dir>/*.cpp -> test_<dir>.
function(cellfly_test_suite dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${dir} ${sources})
  target_include_directories(test_${dir} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${dir} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main rapidcheck
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(test_${dir} PRIVATE
    CELLFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CELLFLY_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # The tests are thin over the libraries, which keep the build type's -O3; at -O1 their
  # template-heavy gtest, rapidcheck and JSON code compiles in about two thirds of the time.
  if(CELLFLY_TEST_FLAGS)
    separate_arguments(test_flags UNIX_COMMAND "${CELLFLY_TEST_FLAGS}")
    target_compile_options(test_${dir} PRIVATE ${test_flags})
  endif()
  cellfly_program(test_${dir})
  gtest_discover_tests(test_${dir} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

cellfly_test_suite(geometry cellfly::geometry)
# A few of the decomposition's internal pieces (geometry/src/decomposition/*.hpp) are checked too.
target_include_directories(test_geometry PRIVATE ${PROJECT_SOURCE_DIR}/geometry/src)
cellfly_test_suite(core cellfly::core)
# The core tests also check a few of the library's internal pieces (core/src/global/*.hpp).
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# The OpenCelliD tests write their gzip files with zlib.
find_package(ZLIB REQUIRED)
target_link_libraries(test_core PRIVATE ZLIB::ZLIB)
cellfly_test_suite(verify cellfly::verify)
if(CELLFLY_BUILD_CLI)
  cellfly_test_suite(cli cellfly::core)
  if(TARGET test_cli)
    add_dependencies(test_cli cellfly)
    if(TARGET certify_plan)
      add_dependencies(test_cli certify_plan check_path)
    else()
      set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cli/example_programs_test.cpp PROPERTIES HEADER_FILE_ONLY ON)
    endif()
    target_compile_definitions(test_cli PRIVATE CELLFLY_EXE="$<TARGET_FILE:cellfly>" CELLFLY_VERSION="${PROJECT_VERSION}")
  endif()
endif()

# The installed package, used by another project (tests/package). Skipped in the sanitizer build
# (CELLFLY_SANITIZE): the install rules and the exported targets do not depend on it, so a second
# run there would only add a consumer build to scripts/test's time.
if(CELLFLY_BUILD_CLI AND CELLFLY_INSTALL AND NOT CELLFLY_SANITIZE)
  add_test(NAME package_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCONFIG=$<CONFIG>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
  # COST: start it first, next to the suite, not after it (it takes about 20 s).
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 300 LABELS package COST 1000)
endif()

# The C++ style (.clang-format): checked with the clang-format it was written for; another
# version formats some constructs differently, so the check is registered only with version 14.
find_program(CELLFLY_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(CELLFLY_CLANG_FORMAT)
  execute_process(COMMAND ${CELLFLY_CLANG_FORMAT} --version OUTPUT_VARIABLE clang_format_version)
endif()
if(CELLFLY_CLANG_FORMAT AND clang_format_version MATCHES "version 14\\.")
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CELLFLY_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/format/format_check.cmake)
else()
  message(STATUS "clang-format 14 not found: format_check is not registered")
endif()

if(CELLFLY_FUZZ)
  add_subdirectory(fuzz)
endif()

if(CELLFLY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
