# Identification of actuator friction from measured forces with Ceres
# (docs/friction-fit.md). Sits on core: the fit runs ceres::Jet parameters
# through core's friction_force, the one the energy evaluator uses.
landergait_library(landergait_fitting fitting)
target_link_libraries(landergait_fitting PUBLIC landergait_core PRIVATE Ceres::ceres yaml-cpp)
