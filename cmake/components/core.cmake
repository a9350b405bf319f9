# LanderGait::core: model, dynamics, trajectories, energy evaluator.
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(yaml-cpp)
