// Where glint finds its own files (core/install_paths.h) and the render-time image overrides
// (scene/image_overrides.h) that the CLI and the Python module share.
#include "glint/core/error.h"
#include "glint/core/install_paths.h"
#include "glint/plugin/registry.h"
#include "glint/scene/image_overrides.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace glint {
namespace {

namespace fs = std::filesystem;

// The build tree has the install layout: the paths are those of the build, found from
// libglint_core.so alone.
TEST(InstallPaths, BuildTreeFilesAreFoundFromTheCoreLibrary) {
    const fs::path plugins = fs::canonical(GLINT_PLUGIN_DIR);
    EXPECT_EQ(shipped_plugin_dir(), plugins.string());
    EXPECT_EQ(glint_library_dir(), plugins.parent_path().string());
    EXPECT_TRUE(fs::exists(fs::path(core_library_dir()) / "libglint_core.so"));
    EXPECT_TRUE(fs::exists(fs::path(glint_library_dir()) / "glint_oiio.so"));
    const fs::path config = shipped_ocio_config();
    EXPECT_EQ(config.filename(), "config.ocio");
    EXPECT_TRUE(fs::exists(config)) << config;
    EXPECT_EQ(config.parent_path().parent_path().filename(), "glint"); // <datadir>/glint/ocio
}

TEST(InstallPaths, OcioConfigPrecedence) {
    const char* saved = std::getenv("OCIO");
    const std::string saved_value = saved ? saved : "";
    ::setenv("OCIO", "/from/env.ocio", 1);
    EXPECT_EQ(ocio_config_path("/explicit.ocio"), "/explicit.ocio");
    EXPECT_EQ(ocio_config_path(""), "/from/env.ocio");
    ::unsetenv("OCIO");
    EXPECT_EQ(ocio_config_path(""), shipped_ocio_config());
    if (saved) ::setenv("OCIO", saved_value.c_str(), 1);
}

TEST(InstallPaths, DefaultPluginDirsEndWithTheShippedFolder) {
    const char* saved = std::getenv("GLINT_PLUGIN_PATH");
    const std::string saved_value = saved ? saved : "";
    ::setenv("GLINT_PLUGIN_PATH", "/a::/b", 1);
    EXPECT_EQ(default_plugin_dirs(), (std::vector<std::string>{"/a", "/b", shipped_plugin_dir()}));
    ::unsetenv("GLINT_PLUGIN_PATH");
    EXPECT_EQ(default_plugin_dirs(), std::vector<std::string>{shipped_plugin_dir()});
    if (saved) ::setenv("GLINT_PLUGIN_PATH", saved_value.c_str(), 1);
}

TEST(ImageOverrides, AppliesTheGivenValuesOnly) {
    ImageDesc image;
    image.width = 640;
    image.height = 480;
    image.samples_per_pixel = 4;
    apply_image_overrides(image, ImageOverrides{32, std::nullopt, 1}, "test");
    EXPECT_EQ(image.width, 32);
    EXPECT_EQ(image.height, 480);
    EXPECT_EQ(image.samples_per_pixel, 1);
}

std::string override_error(const ImageOverrides& o) {
    ImageDesc image;
    try {
        apply_image_overrides(image, o, "options --width/--height");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::scene);
        return e.what();
    }
    return "";
}

TEST(ImageOverrides, LimitsAreErrorsWithExactTexts) {
    EXPECT_EQ(override_error({0, std::nullopt, std::nullopt}),
              "error: options --width/--height: width expected an integer in [1, 65536], got 0");
    EXPECT_EQ(override_error({std::nullopt, std::nullopt, 65537}),
              "error: options --width/--height: spp expected an integer in [1, 65536], got 65537");
    // 65536 x 8193 > 2^28 pixels.
    EXPECT_EQ(override_error({65536, 8193, std::nullopt}),
              "error: options --width/--height: 65536x8193 is too large (expected at most 2^28 "
              "pixels)");
    // A refused override leaves the image as it was.
    ImageDesc image;
    EXPECT_THROW(apply_image_overrides(image, ImageOverrides{65536, 8193, 2}, "x"), Error);
    EXPECT_EQ(image.width, ImageDesc{}.width);
    EXPECT_EQ(image.samples_per_pixel, ImageDesc{}.samples_per_pixel);
}

} // namespace
} // namespace glint
