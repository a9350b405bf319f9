# The checkout's commit, looked up at every build (build_info.hpp).
set(LANDERGAIT_GIT_CPP ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(landergait_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${LANDERGAIT_GIT_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${LANDERGAIT_GIT_CPP} COMMENT "Looking up the git commit")
landergait_library(landergait_problems problems ${LANDERGAIT_GIT_CPP})
add_dependencies(landergait_problems landergait_git_commit)
set_source_files_properties(src/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "LANDERGAIT_VERSION=\"${PROJECT_VERSION}\";LANDERGAIT_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";\
LANDERGAIT_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";\
LANDERGAIT_SHARED_LIBS=$<BOOL:${BUILD_SHARED_LIBS}>;LANDERGAIT_IPOPT_VERSION=\"${IPOPT_VERSION}\";\
LANDERGAIT_NLOPT_VERSION=\"${NLopt_VERSION}\";LANDERGAIT_CERES_VERSION=\"${Ceres_VERSION}\";\
LANDERGAIT_EIGEN_VERSION=\"${Eigen3_VERSION}\";LANDERGAIT_YAMLCPP_VERSION=\"${yaml-cpp_VERSION}\"")
target_link_libraries(landergait_problems PUBLIC landergait_core landergait_optim PRIVATE yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto)

# The one executable: lander-gait with subcommands.
file(GLOB LANDERGAIT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(lander-gait ${LANDERGAIT_APP_SOURCES})
target_link_libraries(lander-gait PRIVATE landergait_problems landergait_fitting CLI11::CLI11 Threads::Threads)
landergait_warnings(lander-gait)
# lander-gait bench splits a campaign across MPI ranks when OpenMPI is found (optional).
find_package(MPI COMPONENTS CXX QUIET)  # the C API, through the C++ compiler
# Open MPI is loaded at run time, privately: Ipopt's sequential MUMPS
# defines fake MPI_* functions that must not meet it (problems/app/bench_ranks.cpp).
if(MPI_CXX_FOUND AND MPI_mpi_LIBRARY)
  target_include_directories(lander-gait SYSTEM PRIVATE ${MPI_CXX_INCLUDE_DIRS})
  target_link_libraries(lander-gait PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(lander-gait PRIVATE LANDERGAIT_WITH_MPI LANDERGAIT_MPI_LIBRARY="${MPI_mpi_LIBRARY}")
endif()
target_compile_definitions(lander-gait PRIVATE LANDERGAIT_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/landergait")
set_target_properties(lander-gait PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")  # shared builds
install(TARGETS lander-gait RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
