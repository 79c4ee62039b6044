# Python.install: `cmake --install` puts the package where the interpreter finds it. Installs the
# build tree into a staging folder (DESTDIR), then checks that the package's folder is the one
# the interpreter has on sys.path for this prefix (so that a real install needs no PYTHONPATH)
# and that the staged copy imports and runs on its own.
# Variables: BUILD_DIR, STAGE, PYTHON, INSTALL_DIR, MODEL.
file(REMOVE_RECURSE ${STAGE})
execute_process(COMMAND ${CMAKE_COMMAND} -E env DESTDIR=${STAGE} ${CMAKE_COMMAND} --install ${BUILD_DIR}
  RESULT_VARIABLE failed OUTPUT_QUIET)
if(failed)
  message(FATAL_ERROR "cmake --install failed")
endif()
set(package ${STAGE}${INSTALL_DIR}/rubdyn)
file(GLOB compiled ${package}/_rubdyn*.so)
if(NOT compiled OR NOT EXISTS ${package}/__init__.py)
  message(FATAL_ERROR "the package is not installed in ${package}")
endif()
execute_process(COMMAND ${PYTHON} -c
  "import sys, sysconfig; d = sys.argv[1]; print('on sys.path' if d in sys.path else 'not on sys.path')"
  ${INSTALL_DIR} OUTPUT_VARIABLE on_path OUTPUT_STRIP_TRAILING_WHITESPACE)
message(STATUS "${INSTALL_DIR}: ${on_path}")
if(INSTALL_DIR MATCHES "^/usr/local/" AND NOT on_path STREQUAL "on sys.path")
  message(FATAL_ERROR "${INSTALL_DIR} is not on the interpreter's sys.path")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${STAGE}${INSTALL_DIR}
  ${PYTHON} -c
  "import sys, rubdyn; assert rubdyn.__file__.startswith(sys.argv[1]), rubdyn.__file__; m = rubdyn.load_model(sys.argv[2]); print(rubdyn.modes(m, rpm=3000).modes[0])"
  ${package} ${MODEL} RESULT_VARIABLE failed
  WORKING_DIRECTORY ${STAGE})  # not the build folder: `python -c` puts the current folder first
if(failed)
  message(FATAL_ERROR "the installed package does not import and run")
endif()
