// KHR_draco_mesh_compression (docs/gltf.md "Draco"): tests/data/gltf/draco_sphere.glb is
// draco_sphere.gltf through draco_transcoder (tools/make_draco_test_data.py). Decoded, it has
// the same vertices and triangles within Draco's quantization, renders like the original within
// a stated tolerance, and a corrupt bitstream is a clear error (exit 2), never a crash.
#include "run_glint.h"

#include "glint/core/install_paths.h"
#include "glint/io/gltf_import.h"
#include "io/gltf/gltf_draco.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

using namespace glint;
namespace fs = std::filesystem;

namespace {

fs::path data(const char* name) {
    return fs::path(GLINT_SOURCE_DIR) / "tests" / "data" / "gltf" / name;
}

fs::path temp_dir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("glint-draco-tests-" + std::to_string(::getpid())) / name;
    fs::create_directories(dir);
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    return dir;
}

struct TempRoot {
    ~TempRoot() {
        std::error_code ec;
        fs::remove_all(
            fs::temp_directory_path() / ("glint-draco-tests-" + std::to_string(::getpid())), ec);
    }
} temp_root;

test::CliOutput run_glint(const std::string& args) {
    return test::run_capturing_stdout(test::glint_command() + args + " 2>&1");
}

std::vector<float> read_rgba(const std::string& file) {
    std::vector<float> px;
    auto in = OIIO::ImageInput::open(file);
    if (!in) return px;
    px.resize(static_cast<std::size_t>(in->spec().width) * in->spec().height * 4);
    in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data());
    return px;
}

const ShapeDesc& only_mesh(const GltfAsset& a) {
    EXPECT_EQ(a.shapes.size(), 1u);
    return a.shapes.front();
}

} // namespace

TEST(GltfDraco, DecodedMeshIsTheOriginalWithinDracosQuantization) {
    const GltfAsset plain = import_gltf(data("draco_sphere.gltf").string());
    const GltfAsset draco = import_gltf(data("draco_sphere.glb").string());
    const ShapeDesc& a = only_mesh(plain);
    const ShapeDesc& b = only_mesh(draco);
    ASSERT_EQ(a.vertices.size(), 115u);
    ASSERT_EQ(b.vertices.size(), a.vertices.size());
    ASSERT_EQ(b.indices.size(), a.indices.size());
    ASSERT_EQ(b.normals.size(), b.vertices.size());
    ASSERT_EQ(b.uvs.size(), 2 * b.vertices.size());
    ASSERT_EQ(b.colors.size(), 3 * b.vertices.size());
    // Draco reorders vertices: each decoded one is matched to the nearest original in position
    // and uv (uv tells the seam's twins apart). The transcoder's default quantization
    // (draco_transcoder -h): 11 bits position, 10 texcoord, 8 colour, over each attribute's
    // range, so a value is within half a step of the original: 2/2047/2, 1/1023/2, 1/255/2
    // (ranges 2, 1 and 1).
    std::vector<std::size_t> match(b.vertices.size());
    std::vector<int> hits(a.vertices.size(), 0);
    double pos_err = 0, uv_err = 0, col_err = 0, normal_cos = 1;
    for (std::size_t i = 0; i < b.vertices.size(); ++i) {
        double best = 1e30;
        for (std::size_t j = 0; j < a.vertices.size(); ++j) {
            const double du = b.uvs[2 * i] - a.uvs[2 * j], dv = b.uvs[2 * i + 1] - a.uvs[2 * j + 1];
            const double d = (b.vertices[i] - a.vertices[j]).length2() + du * du + dv * dv;
            if (d < best) best = d, match[i] = j;
        }
        const std::size_t j = match[i];
        ++hits[j];
        for (int k = 0; k < 3; ++k) {
            pos_err = std::max(pos_err, std::fabs(b.vertices[i][k] - a.vertices[j][k]));
            col_err =
                std::max(col_err, std::fabs(double(b.colors[3 * i + k]) - a.colors[3 * j + k]));
        }
        for (int k = 0; k < 2; ++k)
            uv_err = std::max(uv_err, std::fabs(b.uvs[2 * i + k] - a.uvs[2 * j + k]));
        normal_cos = std::min(normal_cos, b.normals[i].dot(a.normals[j]));
    }
    std::cout << "draco vs uncompressed: position " << pos_err << ", uv " << uv_err << ", colour "
              << col_err << ", normal "
              << std::acos(std::min(normal_cos, 1.0)) * 180 / 3.14159265358979 << " degrees\n";
    EXPECT_LE(pos_err, 2.0 / 2047 / 2 + 1e-7);
    EXPECT_LE(uv_err, 1.0 / 1023 / 2 + 1e-7);
    EXPECT_LE(col_err, 1.0 / 255 / 2 + 1e-7);
    // 8-bit octahedral normals (Draco's normal encoding): measured worst 0.68°, bound 1°.
    EXPECT_GE(normal_cos, std::cos(1.0 * 3.14159265358979 / 180)) << std::acos(normal_cos);
    EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }))
        << "the matching is not one-to-one";
    // The same triangles with the same winding: each rotated to start at its smallest index.
    const auto triangles = [](const std::vector<std::uint32_t>& idx, const auto& map) {
        std::vector<std::array<std::size_t, 3>> t;
        for (std::size_t f = 0; f + 2 < idx.size(); f += 3) {
            std::array<std::size_t, 3> v = {map(idx[f]), map(idx[f + 1]), map(idx[f + 2])};
            std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
            t.push_back(v);
        }
        std::sort(t.begin(), t.end());
        return t;
    };
    EXPECT_EQ(triangles(b.indices, [&](std::uint32_t v) { return match[v]; }),
              triangles(a.indices, [](std::uint32_t v) { return std::size_t(v); }));
}

TEST(GltfDraco, RenderEqualsTheUncompressedWithinQuantization) {
    const fs::path dir = temp_dir("render");
    std::vector<std::vector<float>> images;
    for (const char* name : {"draco_sphere.gltf", "draco_sphere.glb"}) {
        const std::string base = (dir / name).string();
        std::ofstream(base + ".yaml") << "glint: 1\nimage: {resolution: [32, 24]}\n"
                                         "camera: {position: [0, 0.5, 3.2], look_at: [0, 0, 0]}\n"
                                         "lights: [{type: directional, direction: [-0.3, -1, "
                                         "-0.5]}]\nshapes: [{type: gltf, file: '"
                                      << data(name).string() << "'}]\n";
        const test::CliOutput r = run_glint("render " + base + ".yaml -o " + base + ".exr");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        images.push_back(read_rgba(base + ".exr"));
    }
    ASSERT_EQ(images[0].size(), images[1].size());
    ASSERT_FALSE(images[0].empty());
    double worst = 0, sum2 = 0;
    int covered = 0;
    for (std::size_t i = 0; i < images[0].size(); ++i) {
        const double d = std::fabs(double(images[0][i]) - images[1][i]);
        worst = std::max(worst, d);
        sum2 += d * d;
        covered += i % 4 == 3 && images[0][i] > 0.5f;
    }
    const double rmse = std::sqrt(sum2 / double(images[0].size()));
    // Quantized normals and vertex colours shade differently by a few 1/255 at most (measured:
    // see docs/gltf.md "Draco"); the silhouette is the same to the pixel.
    EXPECT_GT(covered, 150);
    EXPECT_LE(worst, 0.02);
    EXPECT_LE(rmse, 0.002);
    std::cout << "draco vs uncompressed, 32x24: max abs " << worst << ", rmse " << rmse << "\n";
}

TEST(GltfDraco, CorruptBitstreamIsAClearError) {
    const fs::path dir = temp_dir("corrupt");
    std::ifstream in(data("draco_sphere.glb"), std::ios::binary);
    const std::vector<char> glb((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
    ASSERT_GT(glb.size(), 20u);
    std::uint32_t json = 0;
    for (int k = 0; k < 4; ++k)
        json |= std::uint32_t(static_cast<unsigned char>(glb[12 + k])) << (8 * k);
    const std::size_t payload = 20 + json + 8; // the BIN chunk's data: the Draco bitstream
    struct Case {
        const char* name;
        std::size_t from, to;
        char byte;
        const char* error;
    };
    const Case cases[] = {
        {"header.glb", payload, payload + 5, 'X',
         "not a Draco bitstream (draco: Not a Draco file.)"},
        {"body.glb", payload + 40, payload + 400, '\xA5',
         "cannot decode the Draco bitstream (draco: Failed to decode geometry data.)"},
    };
    for (const Case& c : cases) {
        std::vector<char> bad = glb;
        ASSERT_LT(c.to, bad.size());
        std::fill(bad.begin() + std::ptrdiff_t(c.from), bad.begin() + std::ptrdiff_t(c.to), c.byte);
        const fs::path file = dir / c.name;
        std::ofstream(file, std::ios::binary).write(bad.data(), std::streamsize(bad.size()));
        const test::CliOutput r =
            run_glint("render " + file.string() + " -o " + (dir / "out.png").string());
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find(file.string() +
                                ": error: /meshes/0/primitives/0/extensions/"
                                "KHR_draco_mesh_compression: bufferView 0: " +
                                c.error),
                  std::string::npos)
            << r.output;
        EXPECT_FALSE(fs::exists(dir / "out.png"));
    }
}

TEST(GltfDraco, MissingModuleIsNamedInTheMessage) {
    // The message a Draco primitive gets (as an error of its JSON path, exit 2) when glint was
    // built without libdraco or the module is not installed; the built one loads.
    EXPECT_EQ(gltf::draco_module_error((fs::path(glint_library_dir()) / "glint_draco.so").string()),
              "");
    const std::string missing = "/nonexistent/glint_draco.so";
    const std::string e = gltf::draco_module_error(missing);
    EXPECT_EQ(e.rfind("cannot load the Draco decoder module \"" + missing + "\" (", 0), 0u) << e;
    const std::string tail = "); glint was built without libdraco, or the module or libdraco is "
                             "not installed";
    ASSERT_GE(e.size(), tail.size());
    EXPECT_EQ(e.substr(e.size() - tail.size()), tail) << e;
}
