# The glint Python module (glint_module.cpp), built only when pybind11 is found (Debian
# pybind11-dev, python3-dev; python3-numpy at run time). It is compiled against Debian's
# /usr/bin/python3 unless Python_EXECUTABLE says otherwise: a python3 earlier on PATH (pyenv)
# has other headers and no Debian numpy.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.7 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT pybind11_FOUND)
  message(STATUS "glint: pybind11 not found, the Python module is not built")
  return()
endif()

# NO_EXTRAS: no link-time optimisation or stripping, so the module costs one ordinary compile.
pybind11_add_module(glint_python MODULE NO_EXTRAS glint_module.cpp)
set_target_properties(glint_python PROPERTIES OUTPUT_NAME glint
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(glint_python PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(glint_python PRIVATE glint_core glint_warnings)
add_dependencies(glint_python ${GLINT_PLUGIN_TARGETS} glint_oiio glint)

# Where the module is installed under the prefix: the interpreter's own platlib, relative to its
# data prefix (lib/python3.11/dist-packages on Debian, site-packages elsewhere). Debian's /usr
# prefix uses lib/python3/dist-packages: pass -DGLINT_PYTHON_INSTALL_DIR for it.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
  OUTPUT_VARIABLE _glint_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(GLINT_PYTHON_INSTALL_DIR "${_glint_platlib}" CACHE STRING
    "Folder, relative to the install prefix, that the Python module is installed in")
file(RELATIVE_PATH _glint_lib_from_python /p/${GLINT_PYTHON_INSTALL_DIR} /p/${CMAKE_INSTALL_LIBDIR})
set_target_properties(glint_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_glint_lib_from_python}")
install(TARGETS glint_python LIBRARY DESTINATION ${GLINT_PYTHON_INSTALL_DIR})

set(GLINT_PYTHON_BUILT ON PARENT_SCOPE)
set(GLINT_PYTHON_INSTALL_DIR ${GLINT_PYTHON_INSTALL_DIR} PARENT_SCOPE)
set(GLINT_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
message(STATUS "glint: Python module for ${Python_EXECUTABLE}, installed to "
               "<prefix>/${GLINT_PYTHON_INSTALL_DIR}")
