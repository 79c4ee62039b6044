# libFuzzer harnesses for the model, study and sweep readers and the NASTRAN importer.
#
# RUBDYN_FUZZ=ON (scripts/fuzz.sh configures such a build with clang) builds the harnesses, if the
# compiler links -fsanitize=fuzzer, and makes each a CTest test (label fuzz) that fuzzes for
# RUBDYN_FUZZ_SECONDS from the committed seed corpus (corpus/<reader>/; new inputs go to the build
# tree, never into it). Otherwise, in a build whose compiler is not clang (g++, as CI builds), one
# CTest test runs scripts/fuzz.sh, which configures such a clang build under this build tree.
option(RUBDYN_FUZZ "Build the libFuzzer harnesses of the readers (clang; scripts/fuzz.sh)" OFF)
set(RUBDYN_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz harness runs as a CTest test (s)")
option(RUBDYN_FUZZ_IN_CTEST "Run the fuzz harnesses from CTest in a clang build of their own" ON)

if(RUBDYN_FUZZ)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
  check_cxx_source_compiles(
    "#include <cstddef>
     #include <cstdint>
     extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
    RUBDYN_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT RUBDYN_HAVE_LIBFUZZER)
    message(WARNING "RUBDYN_FUZZ: ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer "
                    "(clang with libclang-rt-14-dev); no fuzz harnesses")
    return()
  endif()
  # What is fuzzed (the io library, toml++, the harnesses) is instrumented for coverage and checked
  # by AddressSanitizer and UndefinedBehaviorSanitizer; the numerical core is built as it comes
  # (scripts/fuzz.sh: -O0), which keeps this build short.
  set(instrument -O1 -g -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(rubdyn_io PRIVATE ${instrument})
  add_library(rubdyn_fuzz_toml OBJECT toml_impl.cpp)
  target_link_libraries(rubdyn_fuzz_toml PRIVATE tomlplusplus::tomlplusplus)
  target_compile_options(rubdyn_fuzz_toml PRIVATE ${instrument})

  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  file(MAKE_DIRECTORY ${artifacts})
  math(EXPR timeout "${RUBDYN_FUZZ_SECONDS} + 120")
  foreach(reader model study sweep nastran)
    add_executable(rubdyn_fuzz_${reader} ${reader}_fuzz.cpp $<TARGET_OBJECTS:rubdyn_fuzz_toml>)
    target_link_libraries(rubdyn_fuzz_${reader} PRIVATE rubdyn::io rubdyn_warnings)
    target_compile_options(rubdyn_fuzz_${reader} PRIVATE ${instrument})
    target_link_options(rubdyn_fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
    # Inputs libFuzzer finds are kept here, for the next run of the same build.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${reader})
    set(dict toml.dict)
    if(reader STREQUAL "nastran")
      set(dict nastran.dict)
    endif()
    file(MAKE_DIRECTORY ${work})
    add_test(NAME Fuzz.${reader}
      COMMAND rubdyn_fuzz_${reader} -max_total_time=${RUBDYN_FUZZ_SECONDS} -timeout=10
        -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1
        -dict=${CMAKE_CURRENT_SOURCE_DIR}/${dict} -artifact_prefix=${artifacts}/${reader}-
        ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(Fuzz.${reader} PROPERTIES LABELS fuzz TIMEOUT ${timeout}
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
  endforeach()
elseif(RUBDYN_FUZZ_IN_CTEST AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  find_program(RUBDYN_CLANGXX NAMES clang++ clang++-14)
  if(RUBDYN_CLANGXX)
    add_test(NAME Fuzz.clang
      COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${RUBDYN_FUZZ_SECONDS}
        ${CMAKE_CURRENT_BINARY_DIR}/clang-build)
    set_tests_properties(Fuzz.clang PROPERTIES LABELS fuzz TIMEOUT 900)
  else()
    message(STATUS "fuzz harnesses: no clang++, so not run (scripts/install-deps.sh installs it)")
  endif()
endif()
