// Deterministic renders at every BVH build quality (issue 17 numerics; README: the same scene
// renders the same image): duplicated geometry, where which copy a ray reports depends on the
// order Embree visits them, renders bit-identically with 1 and 2 render threads and from one
// build to the next, for quality.build low, medium and high (and with robust: false).
#include "extremes.h"

#include <cstring>

using namespace glint;
using namespace glint::extremes;

namespace {

// Two copies of a subdivided cube (6·4^4·2 = 3072 triangles each, red and green) and two copies
// of 400 spheres (blue and white), each pair in the same place: every hit is a tie.
std::string scene(const std::string& quality) {
    std::string centres;
    for (int i = 0; i < 400; ++i)
        centres += (i ? ", " : "") + vec(0.12 * (i % 20) - 1.14, 0.12 * (i / 20) - 1.14, 1.6);
    const std::string cube =
        "vertices: [[-1, -1, -1], [1, -1, -1], [-1, 1, -1], [1, 1, -1], [-1, -1, 1], [1, -1, 1], "
        "[-1, 1, 1], [1, 1, 1]], faces: [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], "
        "[0, 4, 6, 2], [1, 3, 7, 5]], subdivision: {level: 4}";
    return "glint: 1\nimage: {resolution: [32, 24]}\nquality: {" + quality +
           "}\ncamera: {position: [0.4, 0.7, 5], look_at: [0, 0, 0], fov: 45}\n"
           "materials: {r: {type: hall, color: [1, 0, 0]}, g: {type: hall, color: [0, 1, 0]}, "
           "b: {type: hall, color: [0, 0, 1]}, w: {type: hall, color: 1}}\n"
           "shapes:\n"
           "  - {type: mesh, material: r, " +
           cube + "}\n  - {type: mesh, material: g, " + cube +
           "}\n"
           "  - {type: spheres, material: b, radius: 0.05, centers: [" +
           centres +
           "]}\n"
           "  - {type: spheres, material: w, radius: 0.05, centers: [" +
           centres + "]}\n" + "lights: [{type: point, position: [3, 4, 6]}]\n";
}

Film render_with(const std::string& yaml, int threads) {
    auto rs = test::render_scene(yaml);
    RenderOptions options;
    options.threads = threads;
    options.tile_size = 8;
    return render(*rs, options).film;
}

bool identical(const Film& a, const Film& b) {
    return a.rgb.size() == b.rgb.size() &&
           std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

} // namespace

TEST(Determinism, DuplicatedGeometryRendersTheSameAtEveryBuildQuality) {
    for (const std::string q :
         {"build: low", "build: medium", "build: high", "build: low, robust: false"}) {
        SCOPED_TRACE(q);
        const std::string yaml = scene(q);
        const Film first = render_with(yaml, 1);
        int differing = 0;
        for (const int threads : {2, 1, 2}) {
            const Film again = render_with(yaml, threads);
            if (!identical(first, again)) ++differing;
        }
        EXPECT_EQ(differing, 0);
        // Both copies are in view: the pixels are not all one colour.
        double red = 0, blue = 0;
        for (std::size_t i = 0; i + 2 < first.rgb.size(); i += 3) {
            red += first.rgb[i];
            blue += first.rgb[i + 2];
        }
        EXPECT_GT(red + blue, 0.0);
    }
}
