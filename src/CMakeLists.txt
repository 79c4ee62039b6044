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
  analysis/linear_system.cpp
  analysis/modal_analysis.cpp
  analysis/campbell.cpp
  analysis/static_analysis.cpp
)
add_library(rubdyn::rubdyn ALIAS rubdyn)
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
