# The Python module gts (pybind11; README.md here): gts/_gts.*.so + gts/__init__.py, laid out
# in <build>/python so that PYTHONPATH=<build>/python imports it, and installed into
# <prefix>/${GTS_PYTHON_INSTALL_DIR}/gts.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG REQUIRED)
set(GTS_PYTHON_INSTALL_DIR "lib/python3/dist-packages"
    CACHE STRING "install folder of the Python package, relative to the prefix")

pybind11_add_module(_gts MODULE gts_module.cpp)
target_link_libraries(_gts PRIVATE gts::gts)
set_target_properties(_gts PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/gts)
configure_file(gts/__init__.py ${CMAKE_BINARY_DIR}/python/gts/__init__.py COPYONLY)

install(TARGETS _gts LIBRARY DESTINATION ${GTS_PYTHON_INSTALL_DIR}/gts)
install(FILES gts/__init__.py DESTINATION ${GTS_PYTHON_INSTALL_DIR}/gts)

if(BUILD_TESTING)
  add_test(NAME python_pytest
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                   GTS_SOURCE_DIR=${CMAKE_SOURCE_DIR} GTS_CLI=$<TARGET_FILE:gts_cli>
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
endif()
target_compile_definitions(_gts PRIVATE GTS_VERSION="${PROJECT_VERSION}")
