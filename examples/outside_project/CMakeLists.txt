# A project of your own that uses an installed LanderGait:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/LanderGait/is/installed
# COMPONENTS core needs only Eigen and yaml-cpp (no Ceres, NLopt or Ipopt);
# name optim or problems too for the solvers and studies.
cmake_minimum_required(VERSION 3.20)
project(uses_landergait LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(LanderGait REQUIRED COMPONENTS core)
add_executable(uses_landergait main.cpp)
target_link_libraries(uses_landergait PRIVATE LanderGait::core)
