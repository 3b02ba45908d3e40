# The Python package `poly4`: the pybind11 extension _poly4 (the C++ core linked in statically)
# plus the pure-Python layer, assembled in <build>/python/poly4 for the tests and installed with
#   cmake --install build --component python
# into POLY4_PYTHON_INSTALL_DIR (by default the site directory of Python3_EXECUTABLE, e.g.
# /usr/local/lib/python3.11/dist-packages for Debian's /usr/bin/python3), or into the wheel when
# scikit-build-core drives the build (pip install .).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# pybind11 2.12 is the first release that reads NumPy 2's dtype layout (Debian 12's 2.10 does not:
# under NumPy 2 its arrays alias their first element). scripts/install_deps.sh puts PyPI's pybind11 in
# .deps/venv and scripts/build.sh points pybind11_DIR at it; pip install takes it from build-system.requires.
set(POLY4_PYBIND11_MINIMUM 2.12)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "pybind11 >= ${POLY4_PYBIND11_MINIMUM} not found (the Python package needs it): "
    "pip install 'pybind11>=${POLY4_PYBIND11_MINIMUM}' and pass -Dpybind11_DIR=$(python -m pybind11 --cmakedir), "
    "or configure with -DPOLY4_BUILD_PYTHON=OFF")
elseif(pybind11_VERSION VERSION_LESS POLY4_PYBIND11_MINIMUM)
  message(FATAL_ERROR "pybind11 ${pybind11_VERSION} found in ${pybind11_DIR}, but the Python package needs "
    ">= ${POLY4_PYBIND11_MINIMUM} (earlier releases return wrong arrays under NumPy 2): "
    "pip install 'pybind11>=${POLY4_PYBIND11_MINIMUM}' and pass -Dpybind11_DIR=$(python -m pybind11 --cmakedir)")
endif()
message(STATUS "pybind11 ${pybind11_VERSION} (${pybind11_DIR})")

pybind11_add_module(_poly4 src/poly4_module.cpp)
target_link_libraries(_poly4 PRIVATE opencv_poly4_objects Ceres::ceres ${POLY4_OPENCV_MODULES})
target_compile_definitions(_poly4 PRIVATE POLY4_VERSION="${PROJECT_VERSION}")
set(POLY4_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python/poly4)
set_target_properties(_poly4 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${POLY4_PYTHON_BUILD_DIR})

set(POLY4_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(f ${POLY4_PYTHON_FILES})
  configure_file(poly4/${f} ${POLY4_PYTHON_BUILD_DIR}/${f} COPYONLY)
endforeach()

# POLY4_PYTHON_INSTALL_DIR is relative to the install prefix unless given as an absolute path, so that
# cmake --install build --prefix P writes the package under P. By default it is the interpreter's own
# site directory below its prefix: lib/python3.11/dist-packages for Debian's /usr/bin/python3 (whose
# site directory for /usr/local is /usr/local/lib/python3.11/dist-packages), lib/python3.X/site-packages
# for a venv's or a plain CPython's. Under pip (scikit-build-core) the package goes into the wheel.
if(SKBUILD)
  set(POLY4_PYTHON_INSTALL_DIR "." CACHE PATH "where the poly4 package is installed")
else()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c [=[
import sysconfig
site = sysconfig.get_path("platlib", vars={"base": "@P@", "platbase": "@P@"}).split("@P@/", 1)[1]
scheme = getattr(sysconfig, "get_default_scheme", lambda: "")()
print(site[len("local/"):] if scheme == "posix_local" and site.startswith("local/") else site)
]=] OUTPUT_VARIABLE POLY4_DEFAULT_SITE OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(POLY4_PYTHON_INSTALL_DIR "${POLY4_DEFAULT_SITE}" CACHE PATH
      "where the poly4 package is installed (relative: below CMAKE_INSTALL_PREFIX)")
endif()
install(TARGETS _poly4 LIBRARY DESTINATION ${POLY4_PYTHON_INSTALL_DIR}/poly4 COMPONENT python)
foreach(f ${POLY4_PYTHON_FILES})
  install(FILES poly4/${f} DESTINATION ${POLY4_PYTHON_INSTALL_DIR}/poly4 COMPONENT python)
endforeach()
if(NOT SKBUILD)
  # the package's metadata, as pip would write it, so that pip show / pip uninstall opencv-poly4 find it
  set(POLY4_DIST_INFO opencv_poly4-${PROJECT_VERSION}.dist-info)
  set(POLY4_RECORD_FILES poly4/_poly4${PYTHON_MODULE_EXTENSION})
  foreach(f ${POLY4_PYTHON_FILES})
    list(APPEND POLY4_RECORD_FILES poly4/${f})
  endforeach()
  list(APPEND POLY4_RECORD_FILES ${POLY4_DIST_INFO}/METADATA ${POLY4_DIST_INFO}/INSTALLER ${POLY4_DIST_INFO}/RECORD)
  set(POLY4_RECORD "")
  foreach(f ${POLY4_RECORD_FILES})
    string(APPEND POLY4_RECORD "${f},,\n")  # path, no hash, no size: what RECORD allows for files
  endforeach()
  configure_file(dist-info/METADATA.in ${CMAKE_CURRENT_BINARY_DIR}/${POLY4_DIST_INFO}/METADATA @ONLY)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${POLY4_DIST_INFO}/INSTALLER "cmake\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${POLY4_DIST_INFO}/RECORD "${POLY4_RECORD}")
  install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${POLY4_DIST_INFO} DESTINATION ${POLY4_PYTHON_INSTALL_DIR} COMPONENT python)
endif()
if(IS_ABSOLUTE "${POLY4_PYTHON_INSTALL_DIR}")
  set(POLY4_PYTHON_INSTALLED_PACKAGE "${POLY4_PYTHON_INSTALL_DIR}/poly4")
else()
  set(POLY4_PYTHON_INSTALLED_PACKAGE "${CMAKE_INSTALL_PREFIX}/${POLY4_PYTHON_INSTALL_DIR}/poly4")
endif()

if(POLY4_BUILD_TESTS)
  # pytest on the build tree (PYTHONPATH), with Debian's numpy and cv2
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  # after scripts/test.sh (or demo.sh) installed the package: importable from anywhere, no PYTHONPATH,
  # and known to pip
  add_test(NAME python_import_installed
    COMMAND ${Python3_EXECUTABLE} -c "import poly4, os; assert os.path.dirname(poly4.__file__) == '${POLY4_PYTHON_INSTALLED_PACKAGE}', poly4.__file__; print(poly4.__file__, poly4.__version__)"
    WORKING_DIRECTORY /)
  add_test(NAME python_pip_show_installed
    COMMAND ${Python3_EXECUTABLE} -m pip show opencv-poly4 WORKING_DIRECTORY /)
  set_tests_properties(python_pip_show_installed PROPERTIES PASS_REGULAR_EXPRESSION "Version: ${PROJECT_VERSION}")
  set_tests_properties(python_import_installed python_pip_show_installed PROPERTIES ENVIRONMENT "PYTHONPATH=")
  # the wheel, repaired, and pip's NumPy 2 and cv2 4.14 / 5.1 in plain venvs (needs PyPI)
  add_test(NAME python_pip_stack COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/pip_stack.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(python_pip_stack PROPERTIES TIMEOUT 2400)
endif()
