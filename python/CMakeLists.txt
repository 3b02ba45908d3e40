# The Python package `poly4`: the pybind11 extension _poly4 (the C++ core linked in statically)
# plus the pure-Python layer, assembled in <build>/python/poly4 for the tests and installed with
#   cmake --install build --component python
# into POLY4_PYTHON_INSTALL_DIR (by default the site directory of Python3_EXECUTABLE, e.g.
# /usr/local/lib/python3.11/dist-packages for Debian's /usr/bin/python3), or into the wheel when
# scikit-build-core drives the build (pip install .).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(_poly4 src/poly4_module.cpp)
target_link_libraries(_poly4 PRIVATE opencv_poly4_objects Ceres::ceres opencv_core opencv_calib3d)
set(POLY4_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python/poly4)
set_target_properties(_poly4 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${POLY4_PYTHON_BUILD_DIR})

set(POLY4_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(f ${POLY4_PYTHON_FILES})
  configure_file(poly4/${f} ${POLY4_PYTHON_BUILD_DIR}/${f} COPYONLY)
endforeach()

if(SKBUILD)
  set(POLY4_PYTHON_INSTALL_DIR "." CACHE PATH "where the poly4 package is installed")
else()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE POLY4_DEFAULT_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(POLY4_PYTHON_INSTALL_DIR "${POLY4_DEFAULT_SITE}" CACHE PATH "where the poly4 package is installed")
endif()
install(TARGETS _poly4 LIBRARY DESTINATION ${POLY4_PYTHON_INSTALL_DIR}/poly4 COMPONENT python)
foreach(f ${POLY4_PYTHON_FILES})
  install(FILES poly4/${f} DESTINATION ${POLY4_PYTHON_INSTALL_DIR}/poly4 COMPONENT python)
endforeach()

if(POLY4_BUILD_TESTS)
  # pytest on the build tree (PYTHONPATH), and pip install into a fresh venv
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests -k "not venv")
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  # after scripts/test.sh (or demo.sh) installed the package: importable from anywhere, no PYTHONPATH
  add_test(NAME python_import_installed
    COMMAND ${Python3_EXECUTABLE} -c "import poly4, os; assert os.path.dirname(poly4.__file__) == os.path.join('${POLY4_PYTHON_INSTALL_DIR}', 'poly4'), poly4.__file__; print(poly4.__file__)"
    WORKING_DIRECTORY /)
  set_tests_properties(python_import_installed PROPERTIES ENVIRONMENT "PYTHONPATH=")
  add_test(NAME python_pip_install_venv
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_venv_install.py)
  set_tests_properties(python_pip_install_venv PROPERTIES ENVIRONMENT "POLY4_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 1800)
endif()
