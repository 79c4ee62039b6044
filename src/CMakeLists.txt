add_library(rubdyn
  core/error.cpp
  core/units.cpp
  elements/element.cpp
  elements/timoshenko_shaft.cpp
  elements/rigid_disk.cpp
  elements/point_mass.cpp
  elements/spring_damper.cpp
  model/rotor_model.cpp
  model/assembly.cpp
  solvers/dof_partition.cpp
  solvers/quadratic_eigen_dense.cpp
  solvers/quadratic_eigen_sparse.cpp
  solvers/eigenpair_refinement.cpp
  analysis/linear_system.cpp
  analysis/modal_analysis.cpp
  analysis/campbell.cpp
  analysis/static_analysis.cpp
)
add_library(rubdyn::rubdyn ALIAS rubdyn)

# Input and output (TOML, CSV/JSON, pictures) are a separate library so that the numerical core
# does not depend on them.
add_library(rubdyn_io
  io/toml_reader.cpp
  io/model_reader.cpp
  io/atomic_file.cpp
  io/modal_output.cpp
  io/gnuplot.cpp
  io/campbell_plot.cpp
)
add_library(rubdyn::io ALIAS rubdyn_io)
target_link_libraries(rubdyn_io
  PUBLIC rubdyn nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus rubdyn_warnings)
target_include_directories(rubdyn PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(rubdyn
  PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE Spectra::Spectra rubdyn_warnings)
# GCC 12 reports a false -Wuse-after-free inside Spectra's UpperHessenbergEigen (inlined Eigen
# temporaries); it is not in our code, so it is silenced for this one file only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  set_source_files_properties(solvers/quadratic_eigen_sparse.cpp PROPERTIES
    COMPILE_OPTIONS "-Wno-use-after-free")
endif()
