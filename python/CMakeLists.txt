# The Python module `mapcomm` (pybind11): the core and the file adapters bound for experiments,
# sweeps and policies (python/README section in the top README). Built by default when pybind11
# (Debian: pybind11-dev) and Python 3 with its headers (python3-dev) are found; else skipped with a
# message. From the build tree: PYTHONPATH=build/python python3 -c "import mapcomm".
option(MAPCOMM_BUILD_PYTHON "Build the Python module mapcomm (needs pybind11 and Python 3 headers)" ON)
if(NOT MAPCOMM_BUILD_PYTHON)
  return()
endif()
if(MAPCOMM_SANITIZE OR MAPCOMM_FUZZ)
  # An instrumented module needs the sanitizer runtime preloaded into the interpreter.
  message(STATUS "mapcomm Python module: not built in sanitizer and fuzzing builds")
  return()
endif()

# Debian's interpreter, the one python3-numpy and python3-pytest serve: a pyenv or virtualenv
# python3 earlier on PATH would lack them. -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "mapcomm Python module: not built: no Python 3 interpreter with development headers "
                 "(Debian: apt-get install python3-dev)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)  # pybind11 uses the Python3 found above
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "mapcomm Python module: not built: pybind11 not found (Debian: apt-get install pybind11-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE MAPCOMM_NUMPY_MISSING
                OUTPUT_QUIET ERROR_QUIET)
if(MAPCOMM_NUMPY_MISSING)
  message(WARNING "mapcomm Python module: ${Python3_EXECUTABLE} has no numpy (Debian: apt-get install python3-numpy); "
                  "the module builds but needs it to import")
endif()
message(STATUS "mapcomm Python module: built for ${Python3_EXECUTABLE} (${Python3_VERSION}) into ${CMAKE_BINARY_DIR}/python")

# The package: mapcomm/__init__.py (the Python-facing layer) and the extension mapcomm/_core.
set(MAPCOMM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/mapcomm)
pybind11_add_module(mapcomm_python MODULE src/Module.cpp src/Pieces.cpp src/Runs.cpp)
set_target_properties(mapcomm_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${MAPCOMM_PYTHON_DIR})
target_link_libraries(mapcomm_python PRIVATE mapcomm_core mapcomm_io)
configure_file(mapcomm/__init__.py ${MAPCOMM_PYTHON_DIR}/__init__.py COPYONLY)

# cmake --install: into the interpreter's own folder of packages under the install prefix
# (Debian: lib/python3.X/dist-packages, which its python3 searches under /usr/local).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sys; print('lib/python%d.%d/%s' % (sys.version_info[0], sys.version_info[1], 'dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages'))"
  OUTPUT_VARIABLE MAPCOMM_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(MAPCOMM_PYTHON_INSTALL_DIR ${MAPCOMM_PYTHON_SITE} CACHE STRING "Where cmake --install puts the mapcomm package (relative to the prefix)")
install(TARGETS mapcomm_python LIBRARY DESTINATION ${MAPCOMM_PYTHON_INSTALL_DIR}/mapcomm COMPONENT python)
install(FILES mapcomm/__init__.py DESTINATION ${MAPCOMM_PYTHON_INSTALL_DIR}/mapcomm COMPONENT python)
# For tests/python (a sibling folder).
set(MAPCOMM_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
