// Conductor indices in double (issue 17 numerics): a conductor's η and κ reach the Fresnel
// evaluation as the scene wrote them. Near the critical angle of η < 1 (κ = 0, where the
// conductor form is the dielectric one) the reflectance is steep in η: η = 2/3 rounded to float
// (2e-8 off) moves R by 2e-6 at 0.1° and 2.7e-5 at 0.001° below the critical angle (C).
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

// Unpolarised dielectric reflectance, Born & Wolf §1.5.2, in double; 1 past the critical angle.
double dielectric_reference(double cos_i, double eta) {
    const double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0) return 1.0;
    const double cos_t = std::sqrt(1.0 - sin2_t);
    const double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return 0.5 * (rp * rp + rs * rs);
}

} // namespace

TEST(Conductor, IndexBelowOneIsExactAtTheCriticalAngle) {
    // A conductor floor with η = 2/3, κ = 0 under background 1, seen through a 1° view
    // centred on the critical angle asin(2/3) = 41.8103°: each pixel is R(θ) of its own
    // incidence (the mirror term k_s·F with k_s = 1), against the double reference, to 2e-7
    // (the output is float). With η stored as float the worst pixel was off by 1.1e-5.
    const char* camera = "camera: {position: [0, 1, 0], look_at: [0, -0.118033988749895, -1], "
                         "fov: 1}\n";
    const std::string head = std::string("glint: 1\nimage: {resolution: [2, 64]}\n") + camera;
    const RenderResult r = render_yaml(
        head + "background: 1\n"
               "materials: {m: {type: hall, diffuse: 0, specular: 1, fresnel: conductor, "
               "eta: 0.66666666666666667, k: 0}}\n"
               "shapes: [{type: plane, material: m}]\n");
    const SceneDesc desc = test::scene_desc(head);
    const Camera cam(desc.camera, 2, 64, desc.camera.position);
    int below = 0, past = 0;
    double worst = 0.0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 2; ++x) {
            const Vec3d d = cam.generate(x + 0.5, y + 0.5).precise_direction.normalized();
            ASSERT_LT(d.y, 0.0);
            const double f = dielectric_reference(-d.y, 2.0 / 3.0);
            ++(f < 1.0 ? below : past);
            worst = std::max(worst, std::fabs(r.film.pixel(x, y)[0] - f));
        }
    EXPECT_LT(worst, 2e-7);
    EXPECT_GT(below, 20); // both sides of the critical angle are in view
    EXPECT_GT(past, 20);
}
