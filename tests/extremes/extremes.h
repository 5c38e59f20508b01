#pragma once
// Helpers for the extremes suite (docs/extremes.md): render a YAML scene in-process through the
// real load -> validate -> commit -> render stages, collect its errors, run the CLI, compare
// films. Every test in tests/extremes asserts a value (closed form, symmetry or a double
// reference), never only that something ran.
#include "../unit/test_scene.h"

#include "glint/core/error.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace glint::extremes {

inline RenderResult render_yaml(const std::string& yaml) {
    auto scene = test::render_scene(yaml);
    RenderOptions options;
    return render(*scene, options);
}

// Every diagnostic of a scene that fails validation, formatted; empty if it validates.
inline std::vector<std::string> scene_errors(const std::string& yaml,
                                             const std::string& file = "test.yaml") {
    try {
        (void)validate_scene(*parse_yaml_text(yaml, file), test::builtin_registry());
    } catch (const Error& e) {
        std::vector<std::string> out;
        for (const Diagnostic& d : e.diagnostics()) out.push_back(d.format());
        return out;
    }
    return {};
}

// Largest absolute per-channel difference between two films of the same size.
inline double max_abs_diff(const Film& a, const Film& b) {
    EXPECT_EQ(a.rgb.size(), b.rgb.size());
    double m = 0.0;
    for (std::size_t i = 0; i < std::min(a.rgb.size(), b.rgb.size()); ++i)
        m = std::max(m, double(std::fabs(a.rgb[i] - b.rgb[i])));
    return m;
}

// Every channel of every pixel is finite (bit-level: NaN != NaN, and |Inf| fails the bound).
inline std::size_t nonfinite_values(const Film& f) {
    std::size_t n = 0;
    for (float v : f.rgb)
        if (!(v == v) || !(std::fabs(v) <= 3.4028235e38f)) ++n;
    return n;
}

// A fresh folder under the build tree for files the CLI writes.
inline std::filesystem::path work_dir(const std::string& name) {
    std::filesystem::path dir =
        std::filesystem::path(GLINT_TEST_WORK_DIR) / (name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct CliResult {
    int exit_code = -1;
    std::string out, err; // stdout, stderr
};

// Runs `glint ARGS --progress none` in the foreground, capturing stdout and stderr in `dir`,
// with an optional environment prefix (e.g. "GLINT_PLUGIN_PATH=... ").
inline CliResult run_glint(const std::string& args, const std::filesystem::path& dir,
                           const std::string& env = "") {
    const std::string out_file = (dir / "stdout.txt").string();
    const std::string err_file = (dir / "stderr.txt").string();
    const std::string cmd = env + std::string(GLINT_BINARY) + " " + args + " --progress none >" +
                            out_file + " 2>" + err_file;
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(out_file);
    r.err = read_file(err_file);
    return r;
}

// An image read back through OpenImageIO as float RGB (its first three channels: OpenImageIO
// orders an EXR's R, G, B, A first), with its spec.
inline std::vector<float> read_image(const std::string& path, OIIO::ImageSpec& spec) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path;
    if (!in) return {};
    spec = in->spec();
    const int n = std::min(spec.nchannels, 3);
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * n);
    in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, pixels.data());
    return pixels;
}

inline std::string num(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

inline std::string vec(double x, double y, double z) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << x << ", " << y << ", " << z << "]";
    return s.str();
}

// A ray from `o` (render space) along `d`, with its exact double form, as camera rays are.
inline Ray ray_from(const Vec3d& o, const Vec3d& d) {
    Ray r = test::make_ray(to_float(o), to_float(d));
    r.has_precise = true;
    r.precise_origin = o;
    r.precise_direction = d;
    return r;
}

// The render scene of one shape (YAML flow map) under a camera at the origin looking along −z.
inline std::unique_ptr<RenderScene> scene_with(const std::string& shape) {
    return test::render_scene("glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
                              "shapes: [" +
                              shape + "]\n");
}

} // namespace glint::extremes
