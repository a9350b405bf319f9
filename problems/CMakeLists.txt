file(GLOB LANDERGAIT_PROBLEMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(LANDERGAIT_PROBLEMS_SOURCES)
  add_library(landergait_problems ${LANDERGAIT_PROBLEMS_SOURCES})
  add_library(LanderGait::problems ALIAS landergait_problems)
  set_target_properties(landergait_problems PROPERTIES EXPORT_NAME problems)
  target_include_directories(landergait_problems PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(landergait_problems PUBLIC landergait_core landergait_optim PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
  landergait_warnings(landergait_problems)
  install(TARGETS landergait_problems EXPORT LanderGaitTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()

# The one executable: lander-gait with subcommands.
file(GLOB LANDERGAIT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(lander-gait ${LANDERGAIT_APP_SOURCES})
target_link_libraries(lander-gait PRIVATE landergait_core CLI11::CLI11 Threads::Threads
  $<$<TARGET_EXISTS:landergait_problems>:landergait_problems>)
landergait_warnings(lander-gait)
install(TARGETS lander-gait RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
