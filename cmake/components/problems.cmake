# LanderGait::problems: the swing problem and studies (needs core and optim).
landergait_component(core)
landergait_component(optim)
if(NOT LanderGait_SHARED_LIBS)
  find_dependency(yaml-cpp)
  find_dependency(nlohmann_json 3.11)
  find_dependency(OpenSSL COMPONENTS Crypto)
endif()
