landergait_library(landergait_problems problems)
target_link_libraries(landergait_problems PUBLIC landergait_core landergait_optim PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# The one executable: lander-gait with subcommands.
file(GLOB LANDERGAIT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(lander-gait ${LANDERGAIT_APP_SOURCES})
target_link_libraries(lander-gait PRIVATE landergait_problems landergait_fitting CLI11::CLI11 Threads::Threads)
landergait_warnings(lander-gait)
install(TARGETS lander-gait RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
