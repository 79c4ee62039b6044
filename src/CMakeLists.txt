# One library per layer group; sources are picked up by folder so that adding a file needs no edit
# here (CONFIGURE_DEPENDS re-globs on build).
file(GLOB RUBDYN_CORE_SOURCES CONFIGURE_DEPENDS
  core/*.cpp elements/*.cpp model/*.cpp interaction/*.cpp solvers/*.cpp analysis/*.cpp study/*.cpp)
add_library(rubdyn ${RUBDYN_CORE_SOURCES})
add_library(rubdyn::rubdyn ALIAS rubdyn)
# The generated rubdyn/version.hpp lives in the build tree's include/.
target_include_directories(rubdyn PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rubdyn PUBLIC cxx_std_20)
target_compile_options(rubdyn PRIVATE ${RUBDYN_WARNING_FLAGS})
# No public header includes fmt, so it is a private dependency (link-only for a static library).
# Spectra is header-only: its include folders, not the target, so that it stays out of the
# exported link interface.
target_link_libraries(rubdyn PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)
target_include_directories(rubdyn PRIVATE
  $<TARGET_PROPERTY:Spectra::Spectra,INTERFACE_INCLUDE_DIRECTORIES>)

# Input and output (TOML, CSV/JSON, HDF5, pictures) are a separate library so that the numerical
# core does not depend on them. Without HDF5 (RUBDYN_WITH_HDF5=OFF) hdf5_writer_none.cpp replaces
# hdf5_writer.cpp: no .h5 file is written.
file(GLOB RUBDYN_IO_SOURCES CONFIGURE_DEPENDS io/*.cpp)
if(RUBDYN_WITH_HDF5)
  list(REMOVE_ITEM RUBDYN_IO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io/hdf5_writer_none.cpp)
else()
  list(REMOVE_ITEM RUBDYN_IO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io/hdf5_writer.cpp)
endif()
add_library(rubdyn_io ${RUBDYN_IO_SOURCES})
add_library(rubdyn::io ALIAS rubdyn_io)
set_target_properties(rubdyn_io PROPERTIES EXPORT_NAME io)  # rubdyn::io when installed
# The io library's private headers (src/io/detail: the TOML table reader, HDF5 writer, gnuplot,
# atomic files, sweep journals) are included as "io/detail/…"; they are not installed, and the
# validation library, the program and the tests use them the same way.
target_include_directories(rubdyn_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rubdyn_io
  PUBLIC rubdyn nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus)
target_compile_options(rubdyn_io PRIVATE ${RUBDYN_WARNING_FLAGS})
if(RUBDYN_WITH_HDF5)
  target_link_libraries(rubdyn_io PRIVATE hdf5::hdf5)
endif()

# GCC 12 reports a false -Wuse-after-free inside Spectra's UpperHessenbergEigen (inlined Eigen
# temporaries); it is not in our code, so it is silenced for this one file only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  set_source_files_properties(solvers/quadratic_eigen_sparse.cpp PROPERTIES
    COMPILE_OPTIONS "-Wno-use-after-free")
endif()

# The paper's claims and the published verification cases, computed once for the tests and for
# `rubdyn validate` (a layer above io: it reads the committed studies and draws pictures). Not
# installed: the program links it, library users have no need for it.
file(GLOB RUBDYN_VALIDATION_SOURCES CONFIGURE_DEPENDS validation/*.cpp)
add_library(rubdyn_validation ${RUBDYN_VALIDATION_SOURCES})
add_library(rubdyn::validation ALIAS rubdyn_validation)
target_link_libraries(rubdyn_validation PUBLIC rubdyn::rubdyn rubdyn::io
  PRIVATE fmt::fmt rubdyn_warnings)
target_include_directories(rubdyn_validation PRIVATE ${PROJECT_SOURCE_DIR}/src)  # io/detail
