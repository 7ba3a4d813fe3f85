# The Python module `shipmotion` (python/): pybind11 (Debian pybind11-dev) on
# /usr/bin/python3 (python3-dev, python3-numpy). Built into <build>/python/shipmotion/,
# importable from there with PYTHONPATH=<build>/python (the tests do), installed by
# cmake --install under <prefix>/SHIPMOTION_PYTHON_INSTALL_DIR.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # the system interpreter (a pyenv one earlier on PATH has neither numpy nor the headers)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(shipmotion_python_default OFF)
if(NOT SHIPMOTION_SANITIZE AND NOT SHIPMOTION_TSAN AND NOT SHIPMOTION_FUZZ)
  find_package(Python3 COMPONENTS Interpreter Development)
  if(Python3_FOUND)
    set(shipmotion_python_default ON)
  endif()
endif()
option(SHIPMOTION_PYTHON "Build the Python module (pybind11)" ${shipmotion_python_default})
if(NOT SHIPMOTION_PYTHON)
  return()
endif()
if(SHIPMOTION_SANITIZE OR SHIPMOTION_TSAN)
  message(FATAL_ERROR "SHIPMOTION_PYTHON cannot be combined with the sanitizer builds")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(SHIPMOTION_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
# NO_EXTRAS: no link-time optimisation over the static layers (a slow link, no gain here)
pybind11_add_module(shipmotion_python NO_EXTRAS python/shipmotion_module.cpp)
set_target_properties(shipmotion_python PROPERTIES OUTPUT_NAME _shipmotion
                      LIBRARY_OUTPUT_DIRECTORY ${SHIPMOTION_PYTHON_DIR}/shipmotion)
target_compile_options(shipmotion_python PRIVATE ${SHIPMOTION_WARNINGS})
target_link_libraries(shipmotion_python PRIVATE shipmotion)
# the pure-Python part beside the extension
file(GLOB shipmotion_python_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/shipmotion/*.py)
foreach(python_file ${shipmotion_python_files})
  get_filename_component(python_name ${python_file} NAME)
  configure_file(${python_file} ${SHIPMOTION_PYTHON_DIR}/shipmotion/${python_name} COPYONLY)
endforeach()

# relative to the install prefix, so that `cmake --install --prefix P` puts it under P
# (computed, not cached: a cached path would keep the prefix of the first configure)
if(NOT SHIPMOTION_PYTHON_INSTALL_DIR)
  set(SHIPMOTION_PYTHON_INSTALL_DIR
      ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
install(TARGETS shipmotion_python LIBRARY DESTINATION ${SHIPMOTION_PYTHON_INSTALL_DIR}/shipmotion)
install(FILES ${shipmotion_python_files} DESTINATION ${SHIPMOTION_PYTHON_INSTALL_DIR}/shipmotion)
