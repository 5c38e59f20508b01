# Every third-party dependency comes from a Debian 12 package; this file is the only place that
# knows how each one is found, including the three packaging traps of Debian 12 (one comment each).

find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Imath REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(GTest REQUIRED)
# glTF 2.0 import (src/io/gltf/): Debian builds tinygltf as a shared library (README.Debian).
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
# TrueType glyph outlines for `text` shapes (src/geometry/font.cpp); initialised only when a scene
# has a text.
find_package(Freetype REQUIRED)

# Trap 1: OpenColorIO's CMake config resolves its include dir to "/include"; pkg-config is right.
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)

# Trap 2: OpenSubdiv's CMake config references static libraries Debian does not ship; find the
# shared CPU library directly (used by the subdivision issue; found here so set-up fails early).
find_library(OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)

# Trap 3: OpenImageIO's imported target lists /usr/include/opencv4, which does not exist unless
# OpenCV's headers are installed; filter that entry out of its include directories.
find_package(OpenImageIO 2.4 REQUIRED)
foreach(_oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${_oiio_target})
    foreach(_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
      get_target_property(_dirs ${_oiio_target} ${_prop})
      if(_dirs)
        list(FILTER _dirs EXCLUDE REGEX "opencv4")
        set_target_properties(${_oiio_target} PROPERTIES ${_prop} "${_dirs}")
      endif()
    endforeach()
  endif()
endforeach()
