// The double recompute of analytic hits under an instance (issue 17 numerics): an ellipsoid
// (a sphere under a non-uniform scale, placed through an Embree instance) 1e6 from the origin
// must be hit where the double reference says, like a plain sphere. The reference solves the
// ellipsoid's implicit equation Σ((p_i − c_i)/s_i)² = 1 along the exact ray in long double
// (the stable quadratic roots, Press et al., Numerical Recipes §5.6), independently of glint's
// transforms and intersectors.
#include "extremes.h"

#include "glint/render/fresnel.h"

using namespace glint;
using namespace glint::extremes;

namespace {

using L = long double;

struct Ellipsoid {
    Vec3d c, s; // centre (render space) and semi-axes
};

// Both roots of the ray o + t·d against the ellipsoid (NaN when it misses).
void roots(const Ellipsoid& e, const Vec3d& o, const Vec3d& d, L& t0, L& t1) {
    L a = 0, b = 0, cc = -1;
    for (int i = 0; i < 3; ++i) {
        const L f = (L(o[i]) - L(e.c[i])) / L(e.s[i]), g = L(d[i]) / L(e.s[i]);
        a += g * g;
        b += 2 * f * g;
        cc += f * f;
    }
    const L delta = b * b - 4 * a * cc;
    if (delta < 0) {
        t0 = t1 = NAN;
        return;
    }
    const L q = -(b + std::copysign(std::sqrt(delta), b)) / 2;
    t0 = std::min(cc / q, q / a);
    t1 = std::max(cc / q, q / a);
}

Vec3d at(const Vec3d& o, const Vec3d& d, L t) {
    return Vec3d(double(L(o.x) + t * L(d.x)), double(L(o.y) + t * L(d.y)),
                 double(L(o.z) + t * L(d.z)));
}

Vec3d gradient(const Ellipsoid& e, const Vec3d& p) {
    Vec3d g;
    for (int i = 0; i < 3; ++i) g[i] = (p[i] - e.c[i]) / (e.s[i] * e.s[i]);
    return g.normalized();
}

Ray camera_ray(const Vec3d& d) {
    Ray r = test::make_ray(Vec3f(0.0f), to_float(d));
    r.has_precise = true;
    r.precise_origin = Vec3d(0.0);
    r.precise_direction = d;
    return r;
}

struct Errors {
    double camera = 0.0, chord = 0.0;
    double float_t = 0.0; // the camera hit had glint kept Embree's float t (what it did before)
    int rays = 0;
};

// A glass sphere of radius 1 scaled by `scale` and moved 1e6 along every axis, the camera
// 6e-3 in front of it; from a 7×7 grid of camera rays across its outline, the camera hit and
// the far end of the refracted ray (ior 1.5) against the reference.
Errors measure(const Vec3d& scale) {
    const std::string yaml =
        "glint: 1\ncamera: {position: [1e6, 5e5, -2.5e5], look_at: [1e6, 5e5, -250001]}\n"
        "materials: {g: {type: hall, preset: glass}}\n"
        "shapes: [{type: sphere, material: g, transform: [{scale: " +
        vec(scale.x, scale.y, scale.z) + "}, {translate: [1e6, 5e5, -250000.006]}]}]\n";
    auto rs = test::render_scene(yaml);
    // Render space is relative to the camera; this subtraction is exact (Sterbenz).
    const Ellipsoid e{Vec3d(0.0, 0.0, -250000.006 - -250000.0), scale};
    RayCounters counters;
    Errors out;
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j) {
            const Vec3d target =
                e.c + Vec3d(scale.x * 0.28 * (i - 3), scale.y * 0.28 * (j - 3), 0.0);
            const Vec3d d = target.normalized();
            L t0, t1;
            roots(e, Vec3d(0.0), d, t0, t1);
            if (!(t0 > 0)) continue;
            const Hit hit = rs->accel->intersect(camera_ray(d), counters);
            EXPECT_TRUE(hit.valid()) << i << "," << j;
            if (!hit.valid()) continue;
            ++out.rays;
            const Vec3d p = at(Vec3d(0.0), d, t0);
            out.camera = std::max(out.camera, (hit.precise_position - p).length());
            // Embree's float distance, projected onto the ellipsoid as glint did before it
            // recomputed instanced hits in double (its radial direction in object space).
            Vec3d radial = d * double(hit.t) - e.c;
            for (int a = 0; a < 3; ++a) radial[a] /= e.s[a];
            radial = radial.normalized();
            Vec3d old = e.c;
            for (int a = 0; a < 3; ++a) old[a] += e.s[a] * radial[a];
            out.float_t = std::max(out.float_t, (old - p).length());
            // Refracted into the glass with the reference normal, from glint's hit point.
            const Vec3d n = gradient(e, p);
            const auto into = refract(d, n, 1.5);
            EXPECT_TRUE(into.has_value());
            if (!into) continue;
            const Hit far = rs->accel->intersect(leaving_ray(hit, *into), counters);
            EXPECT_TRUE(far.valid()) << i << "," << j;
            if (!far.valid()) continue;
            roots(e, hit.precise_position, *into, t0, t1);
            out.chord = std::max(
                out.chord, (far.precise_position - at(hit.precise_position, *into, t1)).length());
        }
    return out;
}

} // namespace

TEST(InstancedSphere, EllipsoidFarFromTheOriginIsHitWhereTheDoubleReferenceSays) {
    // The plain sphere (uniform scale 1e-3, baked into a sphere record) and an ellipsoid
    // (1e-3 × 1.5e-3 × 0.8e-3, placed through an instance): camera hits and chord ends to
    // 1e-15 (1e-12 of the radius; measured 2.3e-18 and 1.1e-18). Before the fix the
    // ellipsoid kept Embree's float distance: the camera hits computed from it the way glint
    // did are off by more than 1e-12, asserted so that the tolerance keeps its power.
    for (const Vec3d& scale : {Vec3d(1e-3), Vec3d(1e-3, 1.5e-3, 0.8e-3)}) {
        SCOPED_TRACE(testing::Message() << "scale " << scale.x << " " << scale.y << " " << scale.z);
        const Errors e = measure(scale);
        std::printf("scale %g %g %g: camera %.3g chord %.3g float t %.3g rays %d\n", scale.x,
                    scale.y, scale.z, e.camera, e.chord, e.float_t, e.rays);
        EXPECT_GE(e.rays, 29);
        EXPECT_LE(e.camera, 1e-15);
        EXPECT_LE(e.chord, 1e-15);
        EXPECT_GT(e.float_t, 1e-12);
    }
}
