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

} // namespace glint::test
