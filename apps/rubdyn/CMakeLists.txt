add_executable(rubdyn_cli main.cpp commands.cpp speed_list.cpp)
set_target_properties(rubdyn_cli PROPERTIES OUTPUT_NAME rubdyn)
target_link_libraries(rubdyn_cli PRIVATE rubdyn::rubdyn rubdyn::io CLI11::CLI11 rubdyn_warnings)
