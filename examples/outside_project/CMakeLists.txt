# A project of your own that uses an installed LanderGait:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/LanderGait/is/installed
cmake_minimum_required(VERSION 3.20)
project(uses_landergait LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(LanderGait REQUIRED)
add_executable(uses_landergait main.cpp)
target_link_libraries(uses_landergait PRIVATE LanderGait::core)
