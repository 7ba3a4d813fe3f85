# A program of someone else's, built against an installed shipmotion: what
# Package.InstallAndConsume (cmake/package_tests.cmake) builds and runs.
cmake_minimum_required(VERSION 3.20)
project(shipmotion_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(shipmotion 0.2 REQUIRED)
add_executable(app app.cpp)
target_link_libraries(app PRIVATE shipmotion::shipmotion)
target_compile_definitions(app PRIVATE SHIPMOTION_DATA_DIR="${shipmotion_DATA_DIR}")
