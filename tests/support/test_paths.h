// Where the tests find the source tree, the glint binary and the plugins.
//
// The paths are compiled into test_paths.cpp alone, not into every test as macros: an absolute
// path in a compile definition makes each test object unique to its checkout, so ccache could
// never share test objects between clones, worktrees and CI runs (tools/dev sets base_dir for
// that). The test files keep the macro names; this header is force-included into them.
#pragma once

namespace glint::test_paths {
const char* source_dir();
const char* glint_binary();
const char* ocio_config();
const char* plugin_dir();
const char* test_plugin_dir();
const char* extremes_work_dir();
} // namespace glint::test_paths

#define GLINT_SOURCE_DIR (::glint::test_paths::source_dir())
#define GLINT_BINARY (::glint::test_paths::glint_binary())
#define GLINT_OCIO_CONFIG (::glint::test_paths::ocio_config())
#define GLINT_PLUGIN_DIR (::glint::test_paths::plugin_dir())
#define GLINT_TEST_PLUGIN_DIR (::glint::test_paths::test_plugin_dir())
#define GLINT_TEST_WORK_DIR (::glint::test_paths::extremes_work_dir())
