# Short literate programs that use the library (read them top to bottom): each is also a test.
add_executable(rubdyn_example_rotor_criticals rotor_criticals.cpp)
set_target_properties(rubdyn_example_rotor_criticals PROPERTIES OUTPUT_NAME rotor_criticals)
target_link_libraries(rubdyn_example_rotor_criticals PRIVATE rubdyn::rubdyn rubdyn_warnings)

add_executable(rubdyn_example_edit_and_run_study edit_and_run_study.cpp)
set_target_properties(rubdyn_example_edit_and_run_study PROPERTIES OUTPUT_NAME edit_and_run_study)
target_link_libraries(rubdyn_example_edit_and_run_study PRIVATE rubdyn::rubdyn rubdyn::io
  rubdyn_warnings)

# The programs check their own results (exit status 1 if a check fails).
if(RUBDYN_BUILD_TESTS)
  add_test(NAME Example.rotor_criticals COMMAND rubdyn_example_rotor_criticals)
  add_test(NAME Example.edit_and_run_study COMMAND rubdyn_example_edit_and_run_study
    ${PROJECT_SOURCE_DIR}/examples/blade_out/spin_down_6000rpm.toml)
  set_tests_properties(Example.rotor_criticals Example.edit_and_run_study PROPERTIES
    LABELS example TIMEOUT 120)
endif()
