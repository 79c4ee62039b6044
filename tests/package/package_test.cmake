# Checks the rubdyn package from outside: cmake -P package_test.cmake with
#   MODE          install: `cmake --install` RUBDYN_BUILD into WORK/prefix and find it there
#                 (CMAKE_PREFIX_PATH); build: find the build tree's package (rubdyn_DIR)
#   RUBDYN_BUILD  rubdyn's build folder (libraries and the program already built)
#   SOURCE        this folder (tests/package)
#   EXAMPLES      rubdyn's examples/ folder, read by the program
#   WORK          a scratch folder (emptied first)
#   GENERATOR, CXX_COMPILER, CXX_COMPILER_LAUNCHER (optional): as in rubdyn's build
# It configures, builds and runs tests/package, and checks that the package found is the one
# meant, that its program runs, and (install) that installed headers include only installed files.
cmake_minimum_required(VERSION 3.25)

foreach(var MODE RUBDYN_BUILD SOURCE EXAMPLES WORK GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "package_test.cmake: -D${var}=... is required")
  endif()
endforeach()

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${out}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
if(MODE STREQUAL "install")
  set(prefix ${WORK}/prefix)
  run_step("cmake --install" ${CMAKE_COMMAND} --install ${RUBDYN_BUILD} --prefix ${prefix})
  set(locate -DCMAKE_PREFIX_PATH=${prefix})
  set(expected_dir ${prefix}/lib/cmake/rubdyn)

  # Every #include "…" of an installed header names an installed header.
  file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*.hpp)
  foreach(header IN LISTS headers)
    file(STRINGS ${prefix}/include/${header} includes REGEX "^#include \"")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
      if(NOT EXISTS ${prefix}/include/${included})
        message(FATAL_ERROR "installed ${header} includes ${included}, which is not installed")
      endif()
    endforeach()
  endforeach()
  list(LENGTH headers count)
  message(STATUS "${count} installed headers include only installed headers")
elseif(MODE STREQUAL "build")
  set(locate -Drubdyn_DIR=${RUBDYN_BUILD})
  set(expected_dir ${RUBDYN_BUILD})
else()
  message(FATAL_ERROR "package_test.cmake: MODE is install or build, not '${MODE}'")
endif()

set(launcher)
if(CXX_COMPILER_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER})
endif()
# The package registry and the system prefixes are left out, so that only the package meant
# can be found.
run_step("configuring tests/package" ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build
  -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
  ${locate} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
string(REGEX MATCH "found rubdyn ([^ ]+) in ([^\n]+)" found "${step_output}")
set(version "${CMAKE_MATCH_1}")
get_filename_component(found_dir "${CMAKE_MATCH_2}" REALPATH)
get_filename_component(expected_dir "${expected_dir}" REALPATH)
if(NOT found_dir STREQUAL expected_dir)
  message(FATAL_ERROR "found rubdyn in '${found_dir}', expected ${expected_dir}:\n${step_output}")
endif()
message(STATUS "found rubdyn ${version} in ${found_dir}")

run_step("building tests/package" ${CMAKE_COMMAND} --build ${WORK}/build)
if(step_output MATCHES "warning:")
  message(FATAL_ERROR "building tests/package gave warnings:\n${step_output}")
endif()

# The package's program (rubdyn::cli) runs and reports the package's version.
file(READ ${WORK}/build/rubdyn_cli.txt cli)
run_step("rubdyn --version" ${cli} --version)
if(NOT step_output STREQUAL "rubdyn ${version}\n")
  message(FATAL_ERROR "${cli} --version printed '${step_output}', expected rubdyn ${version}")
endif()
message(STATUS "${cli} --version: ${step_output}")

execute_process(COMMAND ${WORK}/build/package_test ${EXAMPLES} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "package_test failed (${rc})")
endif()
