cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(GLINT_WERROR "Treat compiler warnings as errors" OFF)
option(GLINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

option(GLINT_PYTHON "Build the Python module (python/) when pybind11 is found" ON)
# libFuzzer targets (tests/fuzz/) instead of the test suite; needs clang (tools/dev fuzz).
option(GLINT_FUZZ "Build the libFuzzer targets with ASan and UBSan (clang)" OFF)

# The build tree has the layout of an installed prefix (bin/, <libdir>/glint/plugins/,
# share/glint/), so that glint finds its files relative to libglint_core.so the same way in both
# (include/glint/core/install_paths.h).
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(GLINT_LIBRARY_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/glint)
set(GLINT_PLUGIN_DIR ${GLINT_LIBRARY_DIR}/plugins)
set(GLINT_DATA_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/glint)
# Relative paths of the install layout, for RPATHs ($ORIGIN/...) and the data lookup.
file(RELATIVE_PATH GLINT_LIB_FROM_BIN /p/${CMAKE_INSTALL_BINDIR} /p/${CMAKE_INSTALL_LIBDIR})
file(RELATIVE_PATH GLINT_DATA_FROM_LIBDIR /p/${CMAKE_INSTALL_LIBDIR}
     /p/${CMAKE_INSTALL_DATADIR}/glint)
# Installed folders are rwxr-xr-x whatever the umask: the plugin loader refuses a plugin folder
# (or a folder above it) that its group or every user may write (src/plugin/plugin_trust.cpp).
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
    GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

include(cmake/Dependencies.cmake)

# Warnings for our code only. Never the fast-math flags: they delete the isfinite() guards that
# keep NaN rays away from Embree (numerics.md §0 item 10).
add_library(glint_warnings INTERFACE)
target_compile_options(glint_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wnon-virtual-dtor -Woverloaded-virtual
                       # GCC 12 reports a false -Wrestrict inside std::string concatenation at -O3
                       # (GCC bug 105329); it is not about our code. (Clang has no such option.)
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       # Clang (the fuzz build) flags `bool & bool`, which is_valid_ray uses on
                       # purpose: every query's checks combined without branches (src/accel/ray.cpp).
                       $<$<CXX_COMPILER_ID:Clang>:-Wno-bitwise-instead-of-logical>)
if(GLINT_WERROR)
  target_compile_options(glint_warnings INTERFACE -Werror)
endif()
if(GLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (libFuzzer): use tools/dev fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GLINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

file(GLOB_RECURSE GLINT_CORE_SOURCES CONFIGURE_DEPENDS
     src/core/*.cpp src/scene/*.cpp src/plugin/*.cpp src/accel/*.cpp src/geometry/*.cpp
     src/render/*.cpp src/image/*.cpp src/io/*.cpp)
list(FILTER GLINT_CORE_SOURCES EXCLUDE REGEX "/src/image/oiio/|/src/io/gltf/draco/")
# Shared, so that plugins (dlopen'ed shared libraries) and the executables use one copy of it.
add_library(glint_core SHARED ${GLINT_CORE_SOURCES})
target_include_directories(glint_core PUBLIC include PRIVATE src)
target_compile_definitions(glint_core PUBLIC GLINT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(glint_core
  PUBLIC Imath::Imath
  PRIVATE glint_warnings embree TBB::tbb yaml-cpp OpenEXR::OpenEXR PkgConfig::OCIO
          TinyGLTF::TinyGLTF Freetype::Freetype ${OSD_CPU_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(glint_core SYSTEM PRIVATE ${OSD_INCLUDE_DIR})
# For this one file, so that a change of layout recompiles nothing else.
set_source_files_properties(src/core/install_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "GLINT_DATA_FROM_LIBDIR=\"${GLINT_DATA_FROM_LIBDIR}\"")

# OpenImageIO lives in a module loaded on first use (src/image/oiio/oiio_module.h says why):
# lib/glint/glint_oiio.so, beside libglint_core.so.
add_library(glint_oiio MODULE src/image/oiio/oiio_module.cpp)
set_target_properties(glint_oiio PROPERTIES
  PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${GLINT_LIBRARY_DIR} CXX_VISIBILITY_PRESET hidden)
target_link_libraries(glint_oiio PRIVATE glint_warnings OpenImageIO::OpenImageIO)

# The Draco decoder (KHR_draco_mesh_compression) likewise: lib/glint/glint_draco.so, loaded only
# when a glTF file needs a Draco primitive decoded (src/io/gltf/draco/draco_module.h). Without
# libdraco the module is not built and such files are refused with a message saying so.
pkg_check_modules(DRACO IMPORTED_TARGET draco)
if(DRACO_FOUND)
  add_library(glint_draco MODULE src/io/gltf/draco/draco_module.cpp
                          src/io/gltf/draco/bounded_decoder.cpp)
  set_target_properties(glint_draco PROPERTIES
    PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${GLINT_LIBRARY_DIR} CXX_VISIBILITY_PRESET hidden)
  target_link_libraries(glint_draco PRIVATE glint_warnings PkgConfig::DRACO)
  set(GLINT_DRACO_TARGET glint_draco)
else()
  message(WARNING "libdraco (libdraco-dev) not found: glTF files with Draco primitives will be "
                  "refused")
  set(GLINT_DRACO_TARGET "")
endif()

file(GLOB GLINT_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(glint ${GLINT_CLI_SOURCES})
target_include_directories(glint PRIVATE src)
target_link_libraries(glint PRIVATE glint_core glint_warnings TBB::tbb)
# The installed binary finds libglint_core.so with no LD_LIBRARY_PATH.
set_target_properties(glint PROPERTIES INSTALL_RPATH "$ORIGIN/${GLINT_LIB_FROM_BIN}")

# The OCIO config ships in glint's data folder so an installed or built glint finds it unaided.
add_custom_command(TARGET glint POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GLINT_DATA_DIR}/ocio
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_SOURCE_DIR}/config/ocio/config.ocio
          ${GLINT_DATA_DIR}/ocio/config.ocio)
file(MAKE_DIRECTORY ${GLINT_PLUGIN_DIR})

# One shared library per plugin: plugins/<kind>/<type>.cpp -> lib/glint/plugins/<type>.so.
file(GLOB GLINT_PLUGIN_SOURCES CONFIGURE_DEPENDS plugins/*/*.cpp)
set(GLINT_PLUGIN_TARGETS "")
foreach(source ${GLINT_PLUGIN_SOURCES})
  get_filename_component(type ${source} NAME_WE)
  get_filename_component(kind_dir ${source} DIRECTORY)
  get_filename_component(kind ${kind_dir} NAME)
  add_library(glint_plugin_${type} MODULE ${source})
  # Kind and type for the .note.glint section GLINT_PLUGIN writes (plugin_abi.h).
  target_compile_definitions(glint_plugin_${type} PRIVATE GLINT_PLUGIN_KIND_NAME="${kind}"
                             GLINT_PLUGIN_TYPE_NAME="${type}")
  set_target_properties(glint_plugin_${type} PROPERTIES
    PREFIX "" OUTPUT_NAME ${type} LIBRARY_OUTPUT_DIRECTORY ${GLINT_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN/../..")
  target_link_libraries(glint_plugin_${type} PRIVATE glint_core glint_warnings)
  if(type STREQUAL "image")
    target_link_libraries(glint_plugin_${type} PRIVATE OpenImageIO::OpenImageIO PkgConfig::OCIO)
    # Its MIP-mapped file writer links OpenImageIO, so it is not in glint_core (the tests build
    # it too: tests/CMakeLists.txt).
    target_sources(glint_plugin_${type} PRIVATE src/image/oiio/mip_texture.cpp)
    target_include_directories(glint_plugin_${type} PRIVATE src)
  endif()
  list(APPEND GLINT_PLUGIN_TARGETS glint_plugin_${type})
endforeach()
add_dependencies(glint ${GLINT_PLUGIN_TARGETS} glint_oiio ${GLINT_DRACO_TARGET})

# Speed/accuracy measurements of subdivision levels (docs/subdivision.md); not a test.
add_executable(bench_subdiv tools/bench_subdiv.cpp)
target_link_libraries(bench_subdiv PRIVATE glint_core glint_warnings)

# The Python module (python/glint_module.cpp). Not in sanitizer builds: an extension loaded
# into an uninstrumented python3 needs libasan preloaded, so tools/dev asan leaves it out.
set(GLINT_PYTHON_BUILT OFF)
if(GLINT_PYTHON AND NOT GLINT_SANITIZE AND NOT GLINT_FUZZ)
  add_subdirectory(python)
endif()

# cmake --install BUILD --prefix P: the standard layout (GNUInstallDirs). docs/install.md.
install(TARGETS glint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS glint_core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS glint_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/glint)
if(DRACO_FOUND)
  install(TARGETS glint_draco LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/glint)
endif()
install(TARGETS ${GLINT_PLUGIN_TARGETS} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/glint/plugins)
install(DIRECTORY include/glint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES config/ocio/config.ocio DESTINATION ${CMAKE_INSTALL_DATADIR}/glint/ocio)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(GLINT_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  enable_testing()
  add_subdirectory(tests)
endif()
