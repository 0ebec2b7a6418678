# ctest package_consumer: installs the build into a fresh prefix, checks what was installed,
# builds tests/package/consumer against it with find_package(cellfly), and checks that the
# consumer's plan of examples/scenarios/default.json is the one the installed `cellfly plan`
# reports.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DSOURCE_DIR=... -DGENERATOR=... -DCXX_COMPILER=...
#         [-DMAKE_PROGRAM=...] [-DCONFIG=...] -P package_test.cmake
foreach(var BUILD_DIR WORK_DIR SOURCE_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "package_test.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()
set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
set(scenario ${SOURCE_DIR}/examples/scenarios/default.json)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --config ${CONFIG})

# What was installed: the command, the package files, and the public headers only.
foreach(f bin/cellfly include/cellfly/core/planner_registry.hpp include/cellfly/geometry/lens.hpp
          include/cellfly/verify/verifier.hpp share/cellfly/scenarios/default.json)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB_RECURSE config_files RELATIVE ${prefix} ${prefix}/*/cmake/cellfly/*)
foreach(f cellflyConfig.cmake cellflyConfigVersion.cmake cellflyTargets.cmake)
  if(NOT config_files MATCHES "(^|;)[^;]*/cmake/cellfly/${f}(;|$)")
    message(FATAL_ERROR "not installed: cmake/cellfly/${f} (installed: ${config_files})")
  endif()
endforeach()
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
list(LENGTH headers header_count)
foreach(h ${headers})
  string(REGEX MATCH "^cellfly/([a-z]+)/" dir_match "${h}")
  if(NOT dir_match OR NOT EXISTS ${SOURCE_DIR}/${CMAKE_MATCH_1}/include/${h})
    message(FATAL_ERROR "installed header ${h} is not a public header of <dir>/include")
  endif()
endforeach()

set(make_program)
if(MAKE_PROGRAM)
  set(make_program -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()

# The installed command finds its bundled scenarios beside itself, from a folder with none.
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=CELLFLY_DATA ${prefix}/bin/cellfly demo --out ${WORK_DIR}/demo
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "cellfly demo: ${prefix}/share/cellfly/scenarios/default.json")
  message(FATAL_ERROR "installed cellfly demo did not use the installed scenarios (${rc}):\n${out}")
endif()

# The reference: the installed command, default method.
run("cellfly plan" ${prefix}/bin/cellfly plan ${scenario} --json ${WORK_DIR}/cli-plan.json)

run("configuring the consumer" ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR}/consumer -B ${consumer_build}
    -G ${GENERATOR} ${make_program} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DCMAKE_BUILD_TYPE=${CONFIG} -DCMAKE_PREFIX_PATH=${prefix})
run("building the consumer" ${CMAKE_COMMAND} --build ${consumer_build} --config ${CONFIG})

foreach(exe consumer_core consumer_verify)
  file(GLOB_RECURSE exe_path ${consumer_build}/${exe})
  if(NOT exe_path)
    message(FATAL_ERROR "${exe} was not built in ${consumer_build}")
  endif()
  list(GET exe_path 0 exe_path)
  run("${exe}" ${exe_path} ${scenario} ${WORK_DIR}/cli-plan.json)
  message(STATUS "${exe}: ${run_output}")
endforeach()
message(STATUS "installed ${header_count} public headers; consumer plans match cellfly plan")
file(REMOVE_RECURSE ${WORK_DIR})
