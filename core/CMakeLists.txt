# Embed the reference lander so the CLI and library work without data/.
set(LANDERGAIT_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_reference_lander.cpp)
add_custom_command(OUTPUT ${LANDERGAIT_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/data/reference_lander.yaml
          -DOUTPUT=${LANDERGAIT_EMBED_CPP} -DSYMBOL=kReferenceLanderYaml
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding data/reference_lander.yaml")

landergait_library(landergait_core core ${LANDERGAIT_EMBED_CPP})
# Ceres for ceres::Jet (automatic differentiation through the templated model).
target_link_libraries(landergait_core PUBLIC Eigen3::Eigen yaml-cpp Ceres::ceres)
