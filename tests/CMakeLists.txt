include(GoogleTest)

# Broken plugins for the loader's error tests, in a folder of their own.
set(GLINT_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test-plugins)
set(GLINT_TEST_PLUGINS "")
# nan_integrator returns NaN/Inf samples on purpose (tests/extremes). planted is no glint plugin
# and writes a marker file from its constructor: the trust tests check it never runs.
foreach(name bad_abi misnamed not_a_plugin nan_integrator planted)
  add_library(glint_test_plugin_${name} MODULE plugins/${name}.cpp)
  set_target_properties(glint_test_plugin_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                        LIBRARY_OUTPUT_DIRECTORY ${GLINT_TEST_PLUGIN_DIR})
  target_link_libraries(glint_test_plugin_${name} PRIVATE glint_core)
  set(kind material)
  set(type ${name})
  if(name STREQUAL "nan_integrator")
    set(kind integrator)
  elseif(name STREQUAL "misnamed")
    set(type something_else)
  endif()
  target_compile_definitions(glint_test_plugin_${name} PRIVATE GLINT_PLUGIN_KIND_NAME="${kind}"
                             GLINT_PLUGIN_TYPE_NAME="${type}")
  list(APPEND GLINT_TEST_PLUGINS glint_test_plugin_${name})
endforeach()
# The checkout's absolute paths live in one small library (tests/support/test_paths.h says why);
# the test sources see them through the force-included header, so their objects are the same in
# every clone and ccache shares them.
add_library(glint_test_paths STATIC support/test_paths.cpp)
target_link_libraries(glint_test_paths PRIVATE glint_warnings)
target_compile_definitions(glint_test_paths PRIVATE
  GLINT_TEST_PATH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GLINT_TEST_PATH_BINARY="$<TARGET_FILE:glint>"
  GLINT_TEST_PATH_OCIO_CONFIG="${CMAKE_SOURCE_DIR}/config/ocio/config.ocio"
  GLINT_TEST_PATH_PLUGIN_DIR="${GLINT_PLUGIN_DIR}"
  GLINT_TEST_PATH_TEST_PLUGIN_DIR="${GLINT_TEST_PLUGIN_DIR}"
  GLINT_TEST_PATH_EXTREMES_WORK_DIR="${CMAKE_BINARY_DIR}/extremes-work")
target_include_directories(glint_test_paths INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_options(glint_test_paths INTERFACE -include test_paths.h)

file(GLOB GLINT_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp e2e/*.cpp)
add_executable(glint_tests ${GLINT_TEST_SOURCES} support/leak_check_environment.cpp
                           support/private_tmpdir_environment.cpp
                           ${CMAKE_SOURCE_DIR}/src/image/oiio/mip_texture.cpp)
target_include_directories(glint_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(glint_tests PRIVATE glint_core glint_warnings GTest::gtest_main embree TBB::tbb
                      OpenImageIO::OpenImageIO OpenEXR::OpenEXR PkgConfig::OCIO TinyGLTF::TinyGLTF)
target_link_libraries(glint_tests PRIVATE glint_test_paths)
add_dependencies(glint_tests glint ${GLINT_TEST_PLUGINS})
gtest_discover_tests(glint_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)

# The extremes suite (docs/extremes.md): numerical edge cases, each against a closed form, a
# symmetry or a double-precision reference.
file(GLOB GLINT_EXTREMES_SOURCES CONFIGURE_DEPENDS extremes/*.cpp)
add_executable(glint_extremes_tests ${GLINT_EXTREMES_SOURCES} support/leak_check_environment.cpp
                           support/private_tmpdir_environment.cpp)
target_include_directories(glint_extremes_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(glint_extremes_tests PRIVATE glint_core glint_warnings GTest::gtest_main
                      embree TBB::tbb OpenImageIO::OpenImageIO PkgConfig::OCIO)
target_link_libraries(glint_extremes_tests PRIVATE glint_test_paths)
add_dependencies(glint_extremes_tests glint ${GLINT_TEST_PLUGINS})
gtest_discover_tests(glint_extremes_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                     TEST_PREFIX "extremes." DISCOVERY_TIMEOUT 60)

# Every scene in scenes/ must validate against docs/scene.schema.json (Debian's python3-jsonschema).
add_test(NAME scene_schema
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_schema.py
                 ${CMAKE_SOURCE_DIR}/docs/scene.schema.json ${CMAKE_SOURCE_DIR}/scenes)

# docs/plugins.md and the plugin part of docs/scene.schema.json are generated from the plugins'
# schemas (tools/dev docs); this fails when they are stale.
add_test(NAME plugin_docs_current
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/plugin_docs.py $<TARGET_FILE:glint>
                 ${CMAKE_SOURCE_DIR} --check)

# Every YAML snippet of README.md and docs/ passes `glint check`, laid over a small base scene
# when it is a fragment (tests/docs_snippets_test.py; a snippet that needs the reader's own files
# says so with a reason).
add_test(NAME docs_snippets
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/docs_snippets_test.py
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE:glint> ${CMAKE_BINARY_DIR}/docs-snippets)

# Image-diff QA against POV-Ray 3.7 at half resolution: every scene with the povray material
# must match (99.5 % of pixels within 1e-3, RMSE <= 1e-3, and its own limits below). The full
# report: tools/dev qa.
find_program(POVRAY_EXECUTABLE povray REQUIRED)

# The OpenJD job template and the Deadline plugin (tools/openjd, tools/deadline): their command
# lines, substituted as the farm would, render a tiny scene and print the progress protocol.
add_test(NAME farm_templates
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/farm_templates_test.py
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE:glint> ${CMAKE_BINARY_DIR}/farm-templates)

# tools/bench's docs/performance.md writer: it rewrites only the blocks it measured and keeps
# everything else; its tables carry the figures given (no benchmark runs).
add_test(NAME bench_doc
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/bench_doc_test.py
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bench-doc)

# A 4-frame × 4-tile job array and its merge on a real single-node Slurm cluster
# (tools/local-slurm starts and stops it); merged frames must equal whole-frame renders. Not in
# the sanitizer build: it runs serially (84 s there, a tenth of that build's suite) and adds
# only Slurm's plumbing to what the Farm tests already run under ASan (tiles, frames, merge).
if(NOT GLINT_SANITIZE)
  add_test(NAME slurm_farm
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/slurm_test.py ${CMAKE_SOURCE_DIR}
                   $<TARGET_FILE:glint> ${CMAKE_BINARY_DIR}/slurm-test)
  set_tests_properties(slurm_farm PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
endif()
# Each scene also within its own limits, about ten times the agreement measured for it
# (tests/data/qa_tolerances.json, written by tools/qa.py --measure-tolerances at this scale).
add_test(NAME qa_povray
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/qa.py $<TARGET_FILE:glint>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/qa --scale 0.5 --threads 1
                 --tolerances ${CMAKE_SOURCE_DIR}/tests/data/qa_tolerances.json)
if(GLINT_SANITIZE)
  # The QA gate starts ~50 glint processes that load OpenImageIO (for PNG) with its worker
  # threads; LeakSanitizer's stop-the-world tracer intermittently crashes at exit in such
  # processes ("Tracer caught signal 11", google/sanitizers#1353; seen in one of two CI runs). Leaks are
  # checked by every other test; here ASan and UBSan stay on and only the exit-time leak scan is
  # off.
  set_tests_properties(qa_povray PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()

# cmake --install into a temporary prefix; the installed tree renders a scene with the source
# and build trees hidden, bit-identical to the build tree (tests/install_test.py).
set(_glint_install_test_python "")
if(GLINT_PYTHON_BUILT)
  set(_glint_install_test_python ${GLINT_PYTHON_INSTALL_DIR} ${GLINT_PYTHON_EXECUTABLE})
endif()
add_test(NAME install_tree
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/install_test.py ${CMAKE_COMMAND}
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} $<TARGET_FILE:glint>
                 ${CMAKE_INSTALL_LIBDIR} ${_glint_install_test_python})

# The Python module against the CLI (tests/python/); not built in sanitizer builds.
if(GLINT_PYTHON_BUILT)
  add_test(NAME python_module
           COMMAND ${GLINT_PYTHON_EXECUTABLE} -m unittest -v test_glint
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GLINT_BINARY=$<TARGET_FILE:glint>;PYTHONDONTWRITEBYTECODE=1")
endif()
