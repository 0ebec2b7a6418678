# The Python package cellfly (docs/python.md): the extension module cellfly._cellfly over the
# libraries and the package's Python files, laid out in build/python/cellfly/ so that
# PYTHONPATH=build/python imports it. Skipped with a message when pybind11 or numpy is missing,
# in the sanitizer build (an instrumented extension module needs the sanitizer runtime
# preloaded into the interpreter) and in the fuzzing build.
if(CELLFLY_SANITIZE OR CELLFLY_FUZZ)
  message(STATUS "cellfly Python package: skipped in the sanitizer and fuzzing builds")
  return()
endif()

# Debian's interpreter, whose numpy, pytest and matplotlib are Debian packages, rather than
# another python3 earlier on the PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python_FOUND OR NOT Python_NumPy_FOUND)
  message(STATUS "cellfly Python package: skipped (needs python3-dev and python3-numpy)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "cellfly Python package: skipped (needs pybind11-dev)")
  return()
endif()

# The module links the static libraries into a shared object.
set_target_properties(cellfly_geometry cellfly_core cellfly_verify PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(cellfly_python ${binding_sources})
set_target_properties(cellfly_python PROPERTIES OUTPUT_NAME _cellfly
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cellfly)
target_link_libraries(cellfly_python PRIVATE cellfly::verify cellfly::core nlohmann_json::nlohmann_json)
target_compile_definitions(cellfly_python PRIVATE CELLFLY_VERSION="${PROJECT_VERSION}")
cellfly_warnings(cellfly_python)

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cellfly/*.py)
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/cellfly/${name} COPYONLY)
endforeach()

# pytest, one ctest entry per test file, on the build tree's package and cellfly command.
if(CELLFLY_BUILD_TESTS AND TARGET cellfly)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(STATUS "cellfly Python tests: skipped (needs python3-pytest)")
  else()
    file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(f ${test_files})
      get_filename_component(name ${f} NAME_WE)
      add_test(NAME python.${name}
               COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(python.${name} PROPERTIES TIMEOUT 600 ENVIRONMENT
        "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};CELLFLY_EXE=$<TARGET_FILE:cellfly>;CELLFLY_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endif()
endif()
