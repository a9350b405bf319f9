file(GLOB LANDERGAIT_OPTIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(LANDERGAIT_OPTIM_SOURCES)
  add_library(landergait_optim ${LANDERGAIT_OPTIM_SOURCES})
  add_library(LanderGait::optim ALIAS landergait_optim)
  set_target_properties(landergait_optim PROPERTIES EXPORT_NAME optim)
  target_include_directories(landergait_optim PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # run_record.hpp exposes nlohmann::json.
  target_link_libraries(landergait_optim PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
    PRIVATE NLopt::nlopt PkgConfig::IPOPT Ceres::ceres)
  landergait_warnings(landergait_optim)
  install(TARGETS landergait_optim EXPORT LanderGaitTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
