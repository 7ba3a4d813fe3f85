# Tests of the installed package and of the Python module, never under the sanitizers
# (an install would be a build without their flags; the interpreter has none).
if(SHIPMOTION_SANITIZE OR SHIPMOTION_TSAN)
  return()
endif()

# install into a fresh prefix, build and run tests/package/ against it (about 20 s), and
# import the installed Python module
set(shipmotion_package_python "")
if(SHIPMOTION_PYTHON)
  set(shipmotion_package_python -DPYTHON=${Python3_EXECUTABLE}
                                -DPYTHON_INSTALL_DIR=${SHIPMOTION_PYTHON_INSTALL_DIR})
endif()
add_test(NAME Package.InstallAndConsume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/package_test -DVERSION=${PROJECT_VERSION}
                 ${shipmotion_package_python}
                 -P ${PROJECT_SOURCE_DIR}/tests/package/install_and_consume.cmake)
set_tests_properties(Package.InstallAndConsume PROPERTIES LABELS package TIMEOUT 600)

# one ctest per tests/python/test_*.py, pytest on the module in the build tree
if(SHIPMOTION_PYTHON)
  file(GLOB shipmotion_python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(test_file ${shipmotion_python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME Python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/python)
    set_tests_properties(Python.${test_name} PROPERTIES
        LABELS python TIMEOUT 300
        ENVIRONMENT "PYTHONPATH=${SHIPMOTION_PYTHON_DIR};SHIPMOTION_CLI=$<TARGET_FILE:shipmotion_cli>;SHIPMOTION_BUILD_DIR=${CMAKE_BINARY_DIR};SHIPMOTION_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
