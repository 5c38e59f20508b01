// Image comparison metrics against hand-computed values, and sRGB/linear decoding.
#include "glint/core/error.h"
#include "glint/image/compare.h"
#include "glint/image/output.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

using namespace glint;

TEST(Compare, MetricsOfAKnownDifference) {
    Film a(4, 2), b(4, 2);
    // One pixel differs by (0.01, 0, 0.002), another by (0, 0.0005, 0).
    b.set_pixel(1, 0, Color(0.01f, 0.0f, 0.002f));
    b.set_pixel(3, 1, Color(0.0f, 0.0005f, 0.0f));
    const DiffMetrics m = compare_images(a, b, DiffTolerance{1e-3, 0.2, 1e-2});
    EXPECT_NEAR(m.max_abs[0], 0.01, 1e-9);
    EXPECT_NEAR(m.max_abs[1], 0.0005, 1e-9);
    EXPECT_NEAR(m.max_abs[2], 0.002, 1e-9);
    EXPECT_NEAR(m.mean_abs[0], 0.01 / 8, 1e-9);
    const double mse = (0.01 * 0.01 + 0.002 * 0.002 + 0.0005 * 0.0005) / 24.0;
    EXPECT_NEAR(m.rmse, std::sqrt(mse), 1e-9);
    EXPECT_NEAR(m.psnr, 10 * std::log10(1 / mse), 1e-6);
    EXPECT_DOUBLE_EQ(m.fraction_over, 1.0 / 8.0); // only the first pixel is over 1e-3
    EXPECT_EQ(m.worst_x, 1);
    EXPECT_EQ(m.worst_y, 0);
    EXPECT_TRUE(m.pass);
    EXPECT_FALSE(compare_images(a, b, DiffTolerance{1e-3, 0.1, 1e-2}).pass); // fraction
    EXPECT_FALSE(compare_images(a, b, DiffTolerance{1e-3, 0.2, 1e-3}).pass); // rmse
}

TEST(Compare, SizeMismatchCannotBeCompared) {
    EXPECT_THROW(compare_images(Film(2, 2), Film(2, 3), DiffTolerance{}), Error);
}

TEST(Compare, IntegerFilesAreDecodedByTheirTransfer) {
    // The same 16-bit values read as linear (gAMA 1, as POV-Ray's File_Gamma=1.0 writes) and as
    // sRGB (no declaration) decode differently; a float EXR is read as it is.
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("glint_cmp_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const unsigned short value[3] = {32768, 32768, 32768};
    auto write = [&](const std::string& name, bool linear) {
        auto out = OIIO::ImageOutput::create((dir / name).string());
        OIIO::ImageSpec spec(1, 1, 3, OIIO::TypeDesc::UINT16);
        if (linear) spec.attribute("oiio:ColorSpace", "linear"); // written as gAMA 1.0
        out->open((dir / name).string(), spec);
        out->write_image(OIIO::TypeDesc::UINT16, value);
        out->close();
    };
    write("lin.png", true);
    write("srgb.png", false);
    const Film lin = read_linear_image((dir / "lin.png").string(), GLINT_OCIO_CONFIG);
    const Film srgb = read_linear_image((dir / "srgb.png").string(), GLINT_OCIO_CONFIG);
    EXPECT_NEAR(lin.pixel(0, 0)[0], 32768.0 / 65535.0, 1e-6);
    // sRGB decode of 0.50001: ((v + 0.055)/1.055)^2.4
    EXPECT_NEAR(srgb.pixel(0, 0)[0], std::pow((32768.0 / 65535.0 + 0.055) / 1.055, 2.4), 1e-5);
    EXPECT_THROW(read_linear_image((dir / "missing.exr").string(), GLINT_OCIO_CONFIG), Error);
    fs::remove_all(dir);
}
