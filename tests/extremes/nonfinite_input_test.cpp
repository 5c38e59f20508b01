// NaN and Inf in scene values (numerics.md §7 case 24) are rejected at load, each with the key
// and file:line:col, in YAML (.nan, .inf, -.inf, .NaN) and in JSON (NaN, Infinity, 1e999 and
// -1e400 overflow), for positions, radii, colours, light intensities, ior, transforms, the camera,
// mesh vertices and the background. Every error of a file is reported (architecture: errors).
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

struct BadValue {
    const char* scene;
    const char* error;
};

const std::vector<BadValue> k_yaml = {
    {"glint: 1\nshapes: [{type: sphere, center: [.nan, 0, 0]}]\n",
     "test.yaml:2:34: error: shapes[0] key \"center\"[0]: not a number (expected a finite number, "
     "got \".nan\")"},
    {"glint: 1\nshapes: [{type: sphere, radius: .inf}]\n",
     "test.yaml:2:33: error: shapes[0] key \"radius\": not a number (expected a finite number, "
     "got \".inf\")"},
    {"glint: 1\nshapes: [{type: sphere, radius: -.inf}]\n",
     "test.yaml:2:33: error: shapes[0] key \"radius\": not a number (expected a finite number, "
     "got \"-.inf\")"},
    {"glint: 1\nmaterials: {m: {type: hall, color: [0.5, .nan, 0.5]}}\n",
     "test.yaml:2:42: error: material \"m\" key \"color\"[1]: not a number (expected a finite "
     "number, got \".nan\")"},
    {"glint: 1\nmaterials: {m: {type: hall, ior: .nan}}\n",
     "test.yaml:2:34: error: material \"m\" key \"ior\": not a number (expected a finite number, "
     "got \".nan\")"},
    {"glint: 1\nmaterials: {m: {type: hall, ior: .inf}}\n",
     "test.yaml:2:34: error: material \"m\" key \"ior\": not a number (expected a finite number, "
     "got \".inf\")"},
    {"glint: 1\nlights: [{type: point, intensity: [1, 1, .inf]}]\n",
     "test.yaml:2:42: error: lights[0] key \"intensity\"[2]: not a number (expected a finite "
     "number, got \".inf\")"},
    {"glint: 1\nlights: [{type: point, position: [0, .NaN, 0]}]\n",
     "test.yaml:2:38: error: lights[0] key \"position\"[1]: not a number (expected a finite "
     "number, got \".NaN\")"},
    {"glint: 1\nshapes: [{type: sphere, transform: [{translate: [0, .inf, 0]}]}]\n",
     "test.yaml:2:53: error: shapes[0] key \"transform\"[0] translate[1]: not a number (expected "
     "a finite number, got \".inf\")"},
    {"glint: 1\nshapes: [{type: sphere, transform: [{scale: .nan}]}]\n",
     "test.yaml:2:45: error: shapes[0] key \"transform\"[0] scale: not a number (expected a "
     "finite number, got \".nan\")"},
    {"glint: 1\nshapes: [{type: sphere, transform: [{rotate: [0, .nan, 0]}]}]\n",
     "test.yaml:2:50: error: shapes[0] key \"transform\"[0] rotate[1]: not a number (expected a "
     "finite number, got \".nan\")"},
    {"glint: 1\ncamera: {position: [0, 0, .inf]}\n",
     "test.yaml:2:27: error: camera key \"position\"[2]: not a number (expected a finite number, "
     "got \".inf\")"},
    {"glint: 1\ncamera: {fov: .nan}\n",
     "test.yaml:2:15: error: camera key \"fov\": not a number (expected a finite number, got "
     "\".nan\")"},
    {"glint: 1\nbackground: .inf\n",
     "test.yaml:2:13: error: scene key \"background\": not a number (expected a finite number, "
     "got \".inf\")"},
    {"glint: 1\nshapes: [{type: mesh, vertices: [[0, 0, 0], [1, .nan, 0], [0, 1, 0]], "
     "triangles: [[0, 1, 2]]}]\n",
     "test.yaml:2:49: error: shapes[0] key \"vertices\"[1][1]: not a number (expected a finite "
     "number, got \".nan\")"},
};

const std::vector<BadValue> k_json = {
    {"{\"glint\": 1, \"shapes\": [{\"type\": \"sphere\", \"radius\": NaN}]}\n",
     "test.json:1:54: error: shapes[0] key \"radius\": not a number (expected a finite number, "
     "got \"NaN\")"},
    {"{\"glint\": 1, \"shapes\": [{\"type\": \"sphere\", \"radius\": Infinity}]}\n",
     "test.json:1:54: error: shapes[0] key \"radius\": not a number (expected a finite number, "
     "got \"Infinity\")"},
    {"{\"glint\": 1, \"shapes\": [{\"type\": \"sphere\", \"center\": [0, 1e999, 0]}]}\n",
     "test.json:1:58: error: shapes[0] key \"center\"[1]: out of range (expected a finite "
     "number, got \"1e999\")"},
    {"{\"glint\": 1, \"lights\": [{\"type\": \"point\", \"intensity\": -1e400}]}\n",
     "test.json:1:56: error: lights[0] key \"intensity\": out of range (expected a finite "
     "number, got \"-1e400\")"},
};

} // namespace

TEST(NonFiniteInput, YamlValuesAreRejectedNamingTheKeyAndPosition) {
    for (const BadValue& c : k_yaml)
        EXPECT_EQ(scene_errors(c.scene), std::vector<std::string>{c.error}) << c.scene;
}

TEST(NonFiniteInput, JsonValuesAreRejectedNamingTheKeyAndPosition) {
    for (const BadValue& c : k_json)
        EXPECT_EQ(scene_errors(c.scene, "test.json"), std::vector<std::string>{c.error}) << c.scene;
}

TEST(NonFiniteInput, EveryBadValueOfAFileIsReported) {
    // In the order validation meets them: camera, materials, integrator, lights, shapes.
    EXPECT_EQ(scene_errors("glint: 1\n"
                           "camera: {position: [.nan, 0, 5]}\n"
                           "shapes: [{type: sphere, radius: .inf}]\n"
                           "lights: [{type: point, intensity: .nan}]\n"),
              (std::vector<std::string>{
                  "test.yaml:2:21: error: camera key \"position\"[0]: not a number (expected a "
                  "finite number, got \".nan\")",
                  "test.yaml:4:35: error: lights[0] key \"intensity\": not a number (expected a "
                  "finite number, got \".nan\")",
                  "test.yaml:3:33: error: shapes[0] key \"radius\": not a number (expected a "
                  "finite number, got \".inf\")"}));
}

TEST(NonFiniteInput, OverridesAreCheckedLikeTheFile) {
    // `--set` values go through the same reader (tests/unit/bad_scene_test.cpp covers the
    // position text); here through the CLI, with its exit code 2.
    const std::filesystem::path dir = work_dir("nonfinite_set");
    write_file(dir / "s.yaml", "glint: 1\nshapes: [{type: sphere}]\n");
    const CliResult r =
        run_glint("check " + (dir / "s.yaml").string() + " --set shapes.0.radius=.nan", dir);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--set shapes.0.radius:1:1: error: shapes[0] key \"radius\": not a "
                         "number (expected a finite number, got \".nan\")"),
              std::string::npos)
        << r.err;
}

TEST(NonFiniteInput, SphereBeyondEmbreesBoundsIsRejectedNotDropped) {
    // numerics.md §7 case 5: Embree silently drops primitives whose bounds exceed 1.844e18, so a
    // radius of 1e19 must not reach it; radius 0 has no surface.
    EXPECT_EQ(scene_errors("glint: 1\nshapes: [{type: sphere, radius: 1e19}]\n"),
              std::vector<std::string>{"test.yaml:2:33: error: shapes[0] key \"radius\": out of "
                                       "range (expected a number > 0 and <= 1e+15, got 1e+19)"});
    EXPECT_EQ(scene_errors("glint: 1\nshapes: [{type: sphere, radius: 0}]\n"),
              std::vector<std::string>{"test.yaml:2:33: error: shapes[0] key \"radius\": out of "
                                       "range (expected a number > 0 and <= 1e+15, got 0)"});
}

TEST(NonFiniteInput, CameraThatWouldMakeNaNRaysIsRejected) {
    // numerics.md §7 case 24 (NaN camera direction): looking straight down with the default up
    // (0, 1, 0), or up nearly parallel to the view, would give a NaN right vector.
    EXPECT_EQ(scene_errors("glint: 1\ncamera: {position: [0, 5, 0], look_at: [0, 0, 0]}\n"),
              std::vector<std::string>{
                  "test.yaml:2:9: error: camera key \"up\": parallel to the viewing direction or "
                  "zero (expected a vector that is not parallel to look_at - position)"});
    EXPECT_EQ(scene_errors("glint: 1\ncamera: {position: [0, 5, 0], look_at: [0, 4.9999999999, 0], "
                           "up: [0, 1, 1e-20]}\n"),
              std::vector<std::string>{
                  "test.yaml:2:66: error: camera key \"up\": parallel to the viewing direction or "
                  "zero (expected a vector that is not parallel to look_at - position)"});
}
