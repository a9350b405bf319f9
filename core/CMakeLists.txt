file(GLOB LANDERGAIT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(landergait_core ${LANDERGAIT_CORE_SOURCES})
add_library(LanderGait::core ALIAS landergait_core)
set_target_properties(landergait_core PROPERTIES EXPORT_NAME core)
target_include_directories(landergait_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(landergait_core PUBLIC Eigen3::Eigen yaml-cpp Ceres::ceres)
target_compile_definitions(landergait_core PRIVATE
  LANDERGAIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
landergait_warnings(landergait_core)
install(TARGETS landergait_core EXPORT LanderGaitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Embed the reference lander so the CLI and library work without data/.
set(LANDERGAIT_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_reference_lander.cpp)
add_custom_command(OUTPUT ${LANDERGAIT_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/data/reference_lander.yaml
          -DOUTPUT=${LANDERGAIT_EMBED_CPP} -DSYMBOL=kReferenceLanderYaml
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding data/reference_lander.yaml")
target_sources(landergait_core PRIVATE ${LANDERGAIT_EMBED_CPP})
