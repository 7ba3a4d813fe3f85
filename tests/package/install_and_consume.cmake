# Package.InstallAndConsume: installs the build tree into a fresh prefix, configures and
# builds tests/package/ against it with find_package(shipmotion 0.2), and runs it.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DVERSION=... [-DPYTHON=python3
#         -DPYTHON_INSTALL_DIR=lib/python3.11/site-packages] -P install_and_consume.cmake
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (${code}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed bin/shipmotion include/shipmotion/shipmotion.h
                  share/shipmotion/scenarios/roll_decay.yaml
                  lib/cmake/shipmotion/shipmotionConfig.cmake
                  lib/cmake/shipmotion/shipmotionConfigVersion.cmake)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
endforeach()
# the private headers stay private
file(GLOB_RECURSE private_headers ${prefix}/include/*/src/*.h ${prefix}/include/src/*.h)
if(private_headers)
  message(FATAL_ERROR "private headers installed: ${private_headers}")
endif()

run_step("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package
         -B ${WORK_DIR}/consumer -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run_step("build the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer -j 2)
run_step("run the consumer" ${WORK_DIR}/consumer/app ${VERSION})
message(STATUS "${step_output}")
if(NOT step_output MATCHES "consumer ok")
  message(FATAL_ERROR "the consumer did not finish: ${step_output}")
endif()

# the installed Python module imports from the prefix and says the same version
if(PYTHON)
  run_step("import the installed Python module" ${CMAKE_COMMAND} -E env
           PYTHONPATH=${prefix}/${PYTHON_INSTALL_DIR} PYTHONDONTWRITEBYTECODE=1 ${PYTHON} -c
           "import shipmotion, sys\nprint(shipmotion.__version__, shipmotion.__file__)")
  if(NOT step_output MATCHES "^${VERSION} ${prefix}/")
    message(FATAL_ERROR "the installed Python module: ${step_output}")
  endif()
endif()

# an older minor version is refused (SameMinorVersion: 0.2 accepts 0.2.x only)
file(WRITE ${WORK_DIR}/old/CMakeLists.txt
     "cmake_minimum_required(VERSION 3.20)\nproject(old LANGUAGES CXX)\nfind_package(shipmotion 0.1 REQUIRED)\n")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/old -B ${WORK_DIR}/old/build
                        -DCMAKE_PREFIX_PATH=${prefix}
                RESULT_VARIABLE old_code OUTPUT_QUIET ERROR_QUIET)
if(old_code EQUAL 0)
  message(FATAL_ERROR "find_package(shipmotion 0.1) accepted ${VERSION}")
endif()
