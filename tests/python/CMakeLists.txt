# The Python module's tests (pytest, Debian's python3-pytest), one ctest per file, label python.
# They import the module from the build tree and compare with build/bin/mapcomm-simulate.
if(NOT TARGET mapcomm_python OR NOT MAPCOMM_PYTHON_EXECUTABLE)
  message(STATUS "tests/python: not added (the Python module is not built)")
  return()
endif()
file(GLOB MAPCOMM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${MAPCOMM_PYTHON_TESTS})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name} COMMAND ${MAPCOMM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MAPCOMM_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()
