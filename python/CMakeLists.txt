# The Python module (docs/python.md): the compiled _landergait (one bind_*.cpp
# a concern) plus the pure-Python package landergait/, assembled in
# ${CMAKE_BINARY_DIR}/python so that PYTHONPATH=build/python imports it.
file(GLOB LANDERGAIT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (its serial-LTRANS note would be the build's only warning).
pybind11_add_module(_landergait MODULE NO_EXTRAS ${LANDERGAIT_PYTHON_SOURCES})
target_link_libraries(_landergait PRIVATE landergait_problems)
target_include_directories(_landergait PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
landergait_warnings(_landergait)
set(LANDERGAIT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/landergait CACHE INTERNAL "the built Python package")
set_target_properties(_landergait PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LANDERGAIT_PYTHON_DIR})
file(GLOB LANDERGAIT_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/landergait/*.py)
foreach(f ${LANDERGAIT_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${LANDERGAIT_PYTHON_DIR}/${name} COPYONLY)
endforeach()
# Installed next to Debian's own packages' layout: <prefix>/lib/python3/dist-packages/landergait.
set(LANDERGAIT_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "where `make install` puts the Python package")
install(TARGETS _landergait LIBRARY DESTINATION ${LANDERGAIT_PYTHON_INSTALL_DIR}/landergait)
install(FILES ${LANDERGAIT_PYTHON_FILES} DESTINATION ${LANDERGAIT_PYTHON_INSTALL_DIR}/landergait)
