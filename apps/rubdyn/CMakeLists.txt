file(GLOB RUBDYN_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(rubdyn_cli ${RUBDYN_CLI_SOURCES})
set_target_properties(rubdyn_cli PROPERTIES OUTPUT_NAME rubdyn EXPORT_NAME cli)  # rubdyn::cli
target_link_libraries(rubdyn_cli PRIVATE rubdyn::rubdyn rubdyn::io rubdyn::validation CLI11::CLI11
  fmt::fmt nlohmann_json::nlohmann_json Threads::Threads rubdyn_warnings)
target_include_directories(rubdyn_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)  # io/detail
# MPI only here: the library never depends on it (`rubdyn sweep` under mpirun, mpi_context.cpp).
# Without it (RUBDYN_WITH_MPI=OFF) the program is a single process and refuses to run under an
# mpirun of several ranks.
if(RUBDYN_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(rubdyn_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(rubdyn_cli PRIVATE RUBDYN_WITH_MPI=1)
else()
  target_compile_definitions(rubdyn_cli PRIVATE RUBDYN_WITH_MPI=0)
endif()
