cmake_minimum_required(VERSION 3.20)
project(shipmotion VERSION 0.2.0 LANGUAGES CXX)

# C++17: Simbody 3.7's headers (ContactGeometry.h) fail to compile as C++20.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# the static layers link into the Python module (a shared object) too
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# ccache, where installed, makes rebuilds of unchanged files free
find_program(SHIPMOTION_CCACHE ccache)
if(SHIPMOTION_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SHIPMOTION_CCACHE})
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Never define NDEBUG: a Simbody header changes a class layout under NDEBUG and Debian
# built the libraries without it (a Release build with it segfaults in realizeTopology).
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g")

include(GNUInstallDirs)

option(SHIPMOTION_WERROR "Treat the project's own warnings as errors" OFF)
option(SHIPMOTION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHIPMOTION_BENCH "Build the Google Benchmark programs in bench/" ON)
option(SHIPMOTION_FUZZ "Build the libFuzzer target for the scenario reader (needs clang)" OFF)
option(SHIPMOTION_TSAN "Build with ThreadSanitizer (scripts/test.sh runs parallel sweeps with it)" OFF)
option(SHIPMOTION_PCH "Precompile the Simbody, Eigen and GoogleTest headers (faster clean builds; CI and the sanitizer passes of scripts/test.sh turn it on)" OFF)

find_package(Simbody REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)

set(SHIPMOTION_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(SHIPMOTION_WERROR)
  list(APPEND SHIPMOTION_WARNINGS -Werror)
endif()
# the sanitizer builds compile at -O1 (after -O2, so it wins), as the sanitizers' manuals
# advise: on 2 cores it builds about 40% faster than -O2, which keeps CI's two extra passes
# inside its time
if(SHIPMOTION_SANITIZE)
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHIPMOTION_TSAN)
  if(SHIPMOTION_SANITIZE)
    message(FATAL_ERROR "SHIPMOTION_TSAN and SHIPMOTION_SANITIZE cannot be combined")
  endif()
  add_compile_options(-O1 -fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(SHIPMOTION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHIPMOTION_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library, one static library per layer (cmake/layers.cmake), each linking the layer
# below it: shipmotion_core ... shipmotion_app. `shipmotion` is all of them.
include(cmake/layers.cmake)
set(previous_layer "")
foreach(layer IN LISTS SHIPMOTION_LAYERS)
  shipmotion_layer_dir(${layer} layer_dir)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${layer_dir}/*.cpp)
  list(FILTER layer_sources EXCLUDE REGEX ".*/src/app/main\\.cpp$")
  add_library(shipmotion_${layer} STATIC ${layer_sources})
  target_include_directories(shipmotion_${layer} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
  target_compile_options(shipmotion_${layer} PRIVATE ${SHIPMOTION_WARNINGS})
  if(previous_layer)
    target_link_libraries(shipmotion_${layer} PUBLIC shipmotion_${previous_layer})
  else()
    # imported targets: their headers count as system headers, so our warnings stay strict
    target_link_libraries(shipmotion_${layer} PUBLIC SimTKsimbody SimTKmath SimTKcommon
                                                     Eigen3::Eigen yaml-cpp)
    target_compile_definitions(shipmotion_${layer} PUBLIC SHIPMOTION_VERSION="${PROJECT_VERSION}")
  endif()
  set(previous_layer ${layer})
endforeach()
# SHIPMOTION_PCH: one precompiled header for the library's layers (compiled with -fPIC) and
# one for the tests (-fPIE: GCC refuses a header precompiled with the other setting). The
# default build does without, so that it still catches a file that misses an include.
if(SHIPMOTION_PCH)
  set(SHIPMOTION_PCH_HEADERS <Simbody.h> <Eigen/Dense>)
  target_precompile_headers(shipmotion_core PRIVATE ${SHIPMOTION_PCH_HEADERS})
  foreach(layer IN LISTS SHIPMOTION_LAYERS)
    if(NOT layer STREQUAL "core")
      target_precompile_headers(shipmotion_${layer} REUSE_FROM shipmotion_core)
    endif()
  endforeach()
endif()
# the report's JavaScript and CSS (third_party/, src/output/*.js), compiled into the output layer
include(cmake/report_assets.cmake)
# the source tree (where the demo finds its scenario) for the command alone, so that no other
# object depends on where the tree is checked out
target_compile_definitions(shipmotion_app PUBLIC SHIPMOTION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# the Froude-Krylov point loop vectorises at -O2 with GCC's dynamic cost model (the default
# very-cheap model refuses loops whose trip count it cannot prove a multiple of the vector)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(forces/froude_krylov_closed_sum.cpp forces/froude_krylov_point_table.cpp
                              PROPERTIES COMPILE_OPTIONS -fvect-cost-model=dynamic)
endif()
# the hydrodynamics layer reads Capytaine's netCDF files (Debian libnetcdf-dev). The library
# is loaded when the first file is read (src/hydrodynamics/netcdf_runtime.cpp), not linked:
# with its forty dependencies it cost every start of the program about 16 ms in the dynamic
# loader. Only its header is needed to build, and its path to run.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
find_library(SHIPMOTION_NETCDF_SO NAMES netcdf HINTS ${NETCDF_LIBRARY_DIRS} REQUIRED)
get_filename_component(SHIPMOTION_NETCDF_SO_REAL "${SHIPMOTION_NETCDF_SO}" REALPATH)
target_include_directories(shipmotion_hydrodynamics PRIVATE
                           $<TARGET_PROPERTY:PkgConfig::NETCDF,INTERFACE_INCLUDE_DIRECTORIES>)
set_source_files_properties(src/hydrodynamics/netcdf_runtime.cpp PROPERTIES COMPILE_DEFINITIONS
                            SHIPMOTION_NETCDF_LIBRARY="${SHIPMOTION_NETCDF_SO_REAL}")
target_link_libraries(shipmotion_hydrodynamics PUBLIC ${CMAKE_DL_LIBS})
# JSON documents are written with nlohmann-json (Debian nlohmann-json3-dev, header-only,
# src/core/json.h); build-only like CLI11: the public header does not expose it, so the
# installed package does not need it
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
target_link_libraries(shipmotion_core PUBLIC $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# the command line is parsed with CLI11 (Debian libcli11-dev, header-only); a private, build-only
# dependency, so that the installed package does not need it
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(shipmotion_app PRIVATE $<BUILD_INTERFACE:CLI11::CLI11>)
# the public C++ API (include/shipmotion/shipmotion.h), the top layer; its stepped runs
# wait on a thread of their own
find_package(Threads REQUIRED)
target_include_directories(shipmotion_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shipmotion_api PUBLIC Threads::Threads)
add_library(shipmotion INTERFACE)
target_link_libraries(shipmotion INTERFACE shipmotion_${previous_layer})

add_executable(shipmotion_cli src/app/main.cpp)
set_target_properties(shipmotion_cli PROPERTIES OUTPUT_NAME shipmotion)
target_compile_options(shipmotion_cli PRIVATE ${SHIPMOTION_WARNINGS})
target_link_libraries(shipmotion_cli PRIVATE shipmotion)

# Scenario programs (paper figure reproductions and demos): scenarios/*.cpp.
file(GLOB SHIPMOTION_SCENARIO_PROGRAMS CONFIGURE_DEPENDS scenarios/*.cpp)
foreach(program_source ${SHIPMOTION_SCENARIO_PROGRAMS})
  get_filename_component(program_name ${program_source} NAME_WE)
  add_executable(${program_name} ${program_source})
  target_compile_options(${program_name} PRIVATE ${SHIPMOTION_WARNINGS})
  target_link_libraries(${program_name} PRIVATE shipmotion)
endforeach()

# examples/*.cpp: programs on the public API alone (the README's example among them)
file(GLOB SHIPMOTION_EXAMPLES CONFIGURE_DEPENDS examples/*.cpp)
foreach(example_source ${SHIPMOTION_EXAMPLES})
  get_filename_component(example_name ${example_source} NAME_WE)
  add_executable(${example_name} ${example_source})
  target_compile_options(${example_name} PRIVATE ${SHIPMOTION_WARNINGS})
  target_link_libraries(${example_name} PRIVATE shipmotion)
endforeach()

# the Python module (python/): on by default where Python and pybind11 are found, never
# under the sanitizers (the interpreter is not built with them)
include(cmake/python.cmake)

if(SHIPMOTION_FUZZ)
  add_executable(scenario_reader_fuzz tests/fuzz/scenario_reader_fuzz.cpp)
  target_link_libraries(scenario_reader_fuzz PRIVATE shipmotion)
  target_link_options(scenario_reader_fuzz PRIVATE -fsanitize=fuzzer)
endif()

enable_testing()
add_subdirectory(tests)

# cmake --install: the command, the library and its public header, the scenarios, the
# CMake package (find_package(shipmotion 0.2), target shipmotion::shipmotion)
include(cmake/install.cmake)
include(cmake/package_tests.cmake)

if(SHIPMOTION_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
