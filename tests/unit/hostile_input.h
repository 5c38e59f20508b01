#pragma once
// Helpers of the hostile-input tests (issue 17): a scratch folder, loading a file through every
// stage up to commit, and running the real CLI with stderr captured.
#include "gltf_builder.h"
#include "run_glint.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace glint::test {

namespace fs = std::filesystem;

inline fs::path hostile_dir(const std::string& name) {
    const fs::path dir = gltf_temp_root() / ("hostile-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    return dir;
}

struct Outcome {
    bool threw = false;
    ErrorKind kind = ErrorKind::render;
    std::vector<std::string> diagnostics;
};

inline Outcome load_through_commit(const std::string& path) {
    Outcome o;
    try {
        const SceneDesc scene = load_scene(path, {}, builtin_registry());
        (void)build_render_scene(scene, builtin_registry(), AccelOptions{});
    } catch (const Error& e) {
        o.threw = true;
        o.kind = e.kind();
        for (const Diagnostic& d : e.diagnostics()) o.diagnostics.push_back(d.format());
    }
    return o;
}

// `glint ARGS` with stderr captured and stdout discarded.
inline Cli run_glint(const std::string& args) {
    return run_glint_command(glint_command() + args);
}

// The one-quad model of gltf_errors_test.cpp.
inline GltfBuilder quad_model() {
    GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    quad(p, n, uv, idx);
    tinygltf::Node node;
    node.mesh = b.add_mesh(p, n, {}, idx, -1);
    b.add_node(node);
    return b;
}

inline void write_text(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// `glint ARGS -q` run in `dir`, `env` (variables for that one command) before it; stderr
// captured, stdout discarded.
inline Cli run_glint_in(const fs::path& dir, const std::string& args, const std::string& env = "") {
    return run_glint_command("cd '" + dir.string() + "' && " + env + " '" + GLINT_BINARY + "' " +
                             args + " -q");
}

// PNG's pieces (PNG specification §5.3 "Chunk layout", §5.5 "Cyclic redundancy code"): a
// big-endian 32-bit number appended, and the CRC of a chunk's type and data.
inline void append_be32(std::string& s, std::uint32_t v) {
    for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xff);
}
inline std::uint32_t png_crc32(const std::string& bytes) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

// The start of an 8-bit RGB PNG of width x height: the signature, its IHDR chunk and a 2-byte
// IDAT chunk (the start of a zlib stream) without its CRC, for the caller to end or cut.
inline std::string png_up_to_idat_data(std::uint32_t width, std::uint32_t height) {
    std::string png = "\x89PNG\r\n\x1a\n";
    std::string ihdr = "IHDR";
    append_be32(ihdr, width);
    append_be32(ihdr, height);
    ihdr += std::string("\x08\x02\x00\x00\x00", 5); // 8-bit RGB
    append_be32(png, 13);
    png += ihdr;
    append_be32(png, png_crc32(ihdr));
    append_be32(png, 2);
    png += "IDAT\x78\x01";
    return png;
}

} // namespace glint::test
