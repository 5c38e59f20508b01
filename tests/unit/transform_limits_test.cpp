// Transforms whose float inverse Embree cannot represent (issue 17): an ellipsoid scale of 1e-20
// aborted in Embree's ray.valid(), a uniform instance scale of 1e13 vanished. Rejected at
// validation with file:line:col (docs/scene-format.md "Transform operations").
#include "hostile_input.h"

using namespace glint;
namespace fs = std::filesystem;

TEST(TransformLimits, EllipsoidAndInstanceScalesEmbreeCannotInvertAreRejected) {
    // Embree inverts instance matrices in float: scale 1e-20 aborted in ray.valid(), a uniform
    // instance scale of 1e13 made the object vanish, 1e20 aborted.
    struct Case {
        const char* shape;
        const char* message;
    } cases[] = {
        {"{type: sphere, transform: [{scale: [1e-20, 1, 1]}]}",
         ":4:31: error: shapes[0] key \"transform\": scale factor 1e-20 is out of range (expected "
         "the scale factors of the transform within [1e-09, 1e+09]: Embree inverts instance "
         "transforms in float)"},
        {"{type: instance, of: ball, transform: [{scale: 1e13}]}",
         ":4:43: error: shapes[0] key \"transform\": scale factor 1e+13 is out of range (expected "
         "the scale factors of the transform within [1e-09, 1e+09]: Embree inverts instance "
         "transforms in float)"},
        {"{type: instance, of: ball, transform: [{scale: 1e5}, {rotate: [0, 30, 0]}, "
         "{scale: [1e5, 1, 1]}]}",
         ":4:43: error: shapes[0] key \"transform\": scale factor 1e+10 is out of range (expected "
         "the scale factors of the transform within [1e-09, 1e+09]: Embree inverts instance "
         "transforms in float)"},
    };
    const fs::path dir = test::hostile_dir("scale");
    for (const Case& c : cases) {
        SCOPED_TRACE(c.shape);
        const fs::path file = dir / "scale.yaml";
        test::write_text(file,
                         std::string("glint: 1\ndefinitions: {ball: {type: sphere}}\nshapes:\n"
                                     "  - ") +
                             c.shape + "\n");
        const fs::path out = dir / "scale.exr";
        const test::Cli r = test::run_glint("render '" + file.string() + "' -o '" + out.string() +
                                            "' --width 8 --height 8");
        EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
        EXPECT_EQ(r.stderr_text, file.string() + c.message + "\n");
        EXPECT_FALSE(fs::exists(out));
    }
    // The limits themselves are fine.
    EXPECT_NO_THROW(test::scene_desc("glint: 1\ndefinitions: {ball: {type: sphere}}\nshapes:\n"
                                     "  - {type: instance, of: ball, transform: [{scale: 1e9}]}\n"
                                     "  - {type: sphere, transform: [{scale: [1e-9, 1, 1]}]}\n"));
}

TEST(TransformLimits, TinyInstanceFarFromTheCameraIsRejected) {
    // Within the scale range, but 3e9 from the camera at scale 1e-9: the camera is 3e18 away in
    // the ellipsoid's own space, past Embree's FLT_LARGE (1.844e18); this aborted (exit 134).
    const fs::path dir = test::hostile_dir("reach");
    const fs::path file = dir / "far.yaml";
    test::write_text(file, "glint: 1\nimage: {resolution: [8, 8], spp: 1}\nshapes:\n"
                           "  - {type: sphere, transform: [{scale: [1e9, 1e9, 1e-9]}, "
                           "{translate: [0, 0, -3e9]}]}\n");
    const fs::path out = dir / "far.exr";
    const test::Cli r = test::run_glint("render '" + file.string() + "' -o '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, file.string() +
                                 ":4:5: error: shape: the camera is 3e+18 away from it in its own "
                                 "space (scale factor 1e-09 at 3e+09 from the camera; expected "
                                 "at most 1e+17: Embree traces instances in float)\n");
    EXPECT_FALSE(fs::exists(out));
}
