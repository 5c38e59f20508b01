// Filtered textures at a grazing angle (issue 14 "done when": at 1 spp the error against a
// 256 spp reference at least halves): the floors of scenes/grazing_checker.yaml and
// grazing_image.yaml at 48×27, rendered at 1 spp point-sampled and filtered and compared by RMSE
// with a 256 spp point-sampled render (the converged pixel average).
#include "../unit/test_scene.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

using namespace glint;

namespace {

std::string floor_scene(const std::string& floor, int spp) {
    return "glint: 1\nimage: {resolution: [48, 27], spp: " + std::to_string(spp) +
           "}\n"
           "camera: {position: [0, 0.6, 0], look_at: [0, 0.35, -10], fov: 40}\n"
           "background: [0.5, 0.6, 0.8]\n"
           "integrator: {type: whitted, ambient: [1, 1, 1]}\n"
           "materials: {floor: {type: hall, color: " +
           floor +
           "}}\n"
           "shapes: [{type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}]\n";
}

Film film(const std::string& yaml) {
    auto scene = build_render_scene(test::scene_desc(yaml), test::builtin_registry(),
                                    AccelOptions{}, GLINT_OCIO_CONFIG);
    return render(*scene, RenderOptions{}).film;
}

double rmse(const Film& a, const Film& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        sum += (double(a.rgb[i]) - b.rgb[i]) * (double(a.rgb[i]) - b.rgb[i]);
    return std::sqrt(sum / double(a.rgb.size()));
}

void expect_halved(const std::string& point, const std::string& filtered) {
    const Film reference = film(floor_scene(point, 256));
    const double unfiltered = rmse(film(floor_scene(point, 1)), reference);
    const double with_filter = rmse(film(floor_scene(filtered, 1)), reference);
    EXPECT_GT(unfiltered, 0.0);
    EXPECT_LE(2.0 * with_filter, unfiltered) << "RMSE " << unfiltered << " -> " << with_filter;
}

} // namespace

TEST(FilteredTextures, BoxFilteredCheckerHalvesTheErrorAtOneSample) {
    const std::string checker = "{type: checker, size: 0.5, color1: [0.9, 0.9, 0.9], "
                                "color2: [0.05, 0.05, 0.05], filter: ";
    expect_halved(checker + "point}", checker + "box}");
}

TEST(FilteredTextures, MipMappedImageHalvesTheErrorAtOneSample) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("glint_mip_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    // 64×64 texels, 8×8 cells of 8 texels: the checker of the other test, one image per 4 units.
    std::vector<unsigned char> texels(64 * 64 * 3);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int b = 0; b < 3; ++b)
                texels[(y * 64 + x) * 3 + b] = ((x / 8 + y / 8) % 2) ? 13 : 243;
    const std::string file = (dir / "checker.png").string();
    {
        auto out = OIIO::ImageOutput::create(file);
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(file, OIIO::ImageSpec(64, 64, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, texels.data()));
        out->close();
    }
    const std::string image = "{type: image, file: " + file + ", scale: 0.25, mipmap: ";
    expect_halved(image + "none}", image + "anisotropic}");
    fs::remove_all(dir);
}
