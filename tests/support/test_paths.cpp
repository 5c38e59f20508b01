// The one test object that knows its checkout's absolute paths (see test_paths.h).
#include "test_paths.h"

namespace glint::test_paths {
const char* source_dir() { return GLINT_TEST_PATH_SOURCE_DIR; }
const char* glint_binary() { return GLINT_TEST_PATH_BINARY; }
const char* ocio_config() { return GLINT_TEST_PATH_OCIO_CONFIG; }
const char* plugin_dir() { return GLINT_TEST_PATH_PLUGIN_DIR; }
const char* test_plugin_dir() { return GLINT_TEST_PATH_TEST_PLUGIN_DIR; }
const char* extremes_work_dir() { return GLINT_TEST_PATH_EXTREMES_WORK_DIR; }
} // namespace glint::test_paths
