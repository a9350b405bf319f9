# The Simbody virtual prototype: an independent multibody model of the swing
# leg that shares only the lander description with the project's own model.
find_package(Simbody REQUIRED)
file(GLOB VP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(VP_SOURCES)
  add_library(landergait_virtual_prototype ${VP_SOURCES})
  target_include_directories(landergait_virtual_prototype PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_include_directories(landergait_virtual_prototype SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
  target_link_libraries(landergait_virtual_prototype PUBLIC landergait_core landergait_fitting ${Simbody_LIBRARIES})
  # Debian's libsimbody 3.7 is built without NDEBUG, and SimTKcommon's inline
  # code (StateImpl.h: CacheEntryInfo has extra members unless NDEBUG) must be
  # compiled the same way or the program crashes inside Simbody (ODR
  # violation). So every translation unit that includes Simbody's headers
  # drops NDEBUG. virtual_prototype.hpp itself does not include Simbody.
  target_compile_options(landergait_virtual_prototype PRIVATE -UNDEBUG)
  landergait_warnings(landergait_virtual_prototype)
  file(GLOB VP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(VP_TESTS)
    add_executable(test_virtual_prototype ${VP_TESTS})
    target_link_libraries(test_virtual_prototype PRIVATE landergait_virtual_prototype GTest::gtest_main)
    target_include_directories(test_virtual_prototype PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
    target_compile_options(test_virtual_prototype PRIVATE -UNDEBUG)  # includes Simbody.h, see above
    target_compile_definitions(test_virtual_prototype PRIVATE LANDERGAIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
    landergait_warnings(test_virtual_prototype)
    gtest_discover_tests(test_virtual_prototype DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endif()
