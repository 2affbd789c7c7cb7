# A project of a user of braver: builds against an installed braver only (find_package), with no
# path into braver's source or build tree. Configured, built and run by tests/install/install_test.cmake.
cmake_minimum_required(VERSION 3.25)
project(braver_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(braver 0.8 CONFIG REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE braver::diagrams braver::model)
