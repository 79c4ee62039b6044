# The Python module `rubdyn`: a compiled part (_rubdyn, pybind11 over the study layer) and a pure
# Python package around it (builders, plotting). Both are laid out in the build tree as
# <build>/python/rubdyn/, importable with PYTHONPATH=<build>/python, and installed into the
# interpreter's site-packages under the install prefix.
set(RUBDYN_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/rubdyn)

pybind11_add_module(rubdyn_python MODULE NO_EXTRAS
  src/module.cpp
  src/background.cpp
  src/dict_document.cpp
  src/errors.cpp
  src/bind_model.cpp
  src/bind_study.cpp
  src/bind_analyses.cpp
  src/bind_run.cpp
  src/bind_sweep.cpp)
# NO_EXTRAS: no link-time optimisation (the libraries it links are not built for it, and the
# linker would only warn); symbols stay hidden as pybind11 recommends.
set_target_properties(rubdyn_python PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  OUTPUT_NAME _rubdyn
  LIBRARY_OUTPUT_DIRECTORY ${RUBDYN_PYTHON_PACKAGE_DIR})
# io/detail: the TOML table reader, so that dictionaries are read by the file readers' own code.
target_include_directories(rubdyn_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rubdyn_python PRIVATE rubdyn::rubdyn rubdyn::io fmt::fmt
  tomlplusplus::tomlplusplus rubdyn_warnings)

# The pure Python files, copied next to the compiled module on every build.
file(GLOB RUBDYN_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rubdyn/*.py)
set(_copied)
foreach(_source ${RUBDYN_PYTHON_SOURCES})
  get_filename_component(_name ${_source} NAME)
  add_custom_command(OUTPUT ${RUBDYN_PYTHON_PACKAGE_DIR}/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_source} ${RUBDYN_PYTHON_PACKAGE_DIR}/${_name}
    DEPENDS ${_source} VERBATIM)
  list(APPEND _copied ${RUBDYN_PYTHON_PACKAGE_DIR}/${_name})
endforeach()
add_custom_target(rubdyn_python_package ALL DEPENDS ${_copied})
add_dependencies(rubdyn_python rubdyn_python_package)

# site-packages under the install prefix, as the interpreter names it (on Debian with prefix
# /usr/local: /usr/local/lib/python3.11/dist-packages, on its sys.path).
if(NOT DEFINED RUBDYN_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install_dir.py
                          ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE _platlib OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(RUBDYN_PYTHON_INSTALL_DIR ${_platlib} CACHE PATH "Where cmake --install puts the rubdyn package")
endif()
install(TARGETS rubdyn_python LIBRARY DESTINATION ${RUBDYN_PYTHON_INSTALL_DIR}/rubdyn)
install(FILES ${RUBDYN_PYTHON_SOURCES} DESTINATION ${RUBDYN_PYTHON_INSTALL_DIR}/rubdyn)

if(RUBDYN_BUILD_TESTS)
  # The pytest suite and the examples, with the build tree's package first on the path.
  add_test(NAME Python.tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  file(GLOB RUBDYN_PYTHON_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.py)
  set(_python_tests Python.tests)
  foreach(_example ${RUBDYN_PYTHON_EXAMPLES})
    get_filename_component(_name ${_example} NAME_WE)
    add_test(NAME Python.example.${_name}
      COMMAND ${Python_EXECUTABLE} ${_example} --output ${PROJECT_BINARY_DIR}/python-examples/${_name})
    list(APPEND _python_tests Python.example.${_name})
  endforeach()
  add_test(NAME Python.install COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSTAGE=${PROJECT_BINARY_DIR}/python-install-test -DPYTHON=${Python_EXECUTABLE}
    -DINSTALL_DIR=${RUBDYN_PYTHON_INSTALL_DIR}
    -DMODEL=${PROJECT_SOURCE_DIR}/examples/reference_rotor/rotor.toml
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(${_python_tests} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RUBDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR};RUBDYN_CLI=$<TARGET_FILE:rubdyn_cli>;MPLBACKEND=Agg"
    TIMEOUT 600)
endif()
