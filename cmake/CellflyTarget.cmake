# cellfly_library(NAME): a library target cellfly_<NAME> with alias cellfly::<NAME> (exported
# and installed as cellfly::<NAME>), built from every .cpp below <NAME>/src, public headers in
# <NAME>/include. Static unless BUILD_SHARED_LIBS is ON.
function(cellfly_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CELLFLY_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
    # GCC 12 reports -Wrestrict inside libstdc++'s std::string concatenation at -O2 (GCC bug
    # 105651, a false positive); it stays a warning.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
       AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} PRIVATE -Wno-error=restrict)
    endif()
  endif()
  if(CELLFLY_SANITIZE)
    # The instrumentation is for this build's own targets; an installed sanitizer build passes
    # on only the link option, which its static libraries need for the runtime.
    target_compile_options(${target} PUBLIC
      "$<BUILD_INTERFACE:-fsanitize=address,undefined;-fno-omit-frame-pointer;-fno-sanitize-recover=undefined>")
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

# cellfly_program(TARGET): warnings and sanitizers as for a library, plus CELLFLY_PROGRAM_FLAGS.
# The sanitizer build of scripts/test compiles the programs (tests, examples, the cellfly driver)
# at -O0: they are thin over the libraries, which keep -O1, and at -O1 with ASan and UBSan their
# template-heavy test and JSON code took two thirds of the whole run's compile time.
function(cellfly_program target)
  cellfly_warnings(${target})
  if(CELLFLY_PROGRAM_FLAGS)
    separate_arguments(flags UNIX_COMMAND "${CELLFLY_PROGRAM_FLAGS}")
    target_compile_options(${target} PRIVATE ${flags})
  endif()
endfunction()

function(cellfly_library name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(cellfly_${name} ${sources})
  add_library(cellfly::${name} ALIAS cellfly_${name})
  set_target_properties(cellfly_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(cellfly_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_compile_features(cellfly_${name} PUBLIC cxx_std_20)
  cellfly_warnings(cellfly_${name})
endfunction()
