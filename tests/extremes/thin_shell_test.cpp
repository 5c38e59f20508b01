// Thin shells found by secondary rays (issue 17 numerics): two concentric spheres 10 float
// ulps of their distance from the camera apart. Rays that leave one surface (refracted inwards
// from the outer one, reflected back out from the inner one) start on it, offset by its error
// bound (src/accel/ray.cpp), and must find the other surface at the distance the double
// reference gives, not jump it. Reference: the ray's double-precision form against each sphere
// in long double, with the stable roots of Numerical Recipes §5.6.
#include "extremes.h"

#include "glint/render/fresnel.h"

using namespace glint;
using namespace glint::extremes;

namespace {

using L = long double;

// The nearest root above zero of |o + t·d − c|² = r², NaN when none.
L first_root(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r) {
    L a = 0, b = 0, cc = -L(r) * L(r);
    for (int i = 0; i < 3; ++i) {
        const L f = L(o[i]) - L(c[i]), g = L(d[i]);
        a += g * g;
        b += 2 * f * g;
        cc += f * f;
    }
    const L delta = b * b - 4 * a * cc;
    if (delta < 0) return NAN;
    const L q = -(b + std::copysign(std::sqrt(delta), b)) / 2;
    const L t0 = std::min(cc / q, q / a), t1 = std::max(cc / q, q / a);
    return t0 > 0 ? t0 : t1 > 0 ? t1 : L(NAN);
}

Ray camera_ray(const Vec3d& d) {
    Ray r = test::make_ray(Vec3f(0.0f), to_float(d));
    r.has_precise = true;
    r.precise_origin = Vec3d(0.0);
    r.precise_direction = d;
    return r;
}

} // namespace

TEST(ThinShell, SecondaryRaysFindASurfaceTenUlpsAway) {
    // Outer radius 1, inner 1 − g with g = 10 ulp(D), centre D = 4 and 100 from the camera
    // (g = 4.8e-6 and 7.6e-5). From 25 camera hits on the outer sphere (incidence up to 50°):
    // the ray refracted inwards (ior 1.5) hits the inner sphere first; from there the mirror
    // reflection hits the outer sphere from inside. Both at the reference distance to
    // 1e-12·D + 1e-9, and on the right sphere.
    for (const double D : {4.0, 100.0}) {
        const double ulp = std::nextafter(float(D), INFINITY) - float(D);
        const double g = 10.0 * ulp;
        const Vec3d c(0.0, 0.0, -D);
        auto rs = test::render_scene(
            "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
            "materials: {g: {type: hall, preset: glass}}\n"
            "shapes: [{type: sphere, center: " +
            vec(c.x, c.y, c.z) + ", material: g}, {type: sphere, center: " + vec(c.x, c.y, c.z) +
            ", radius: " + num(1.0 - g) + ", material: g}]\n");
        const double inner = 1.0 - g; // num() writes 17 digits: the same double
        const double tolerance = 1e-12 * D + 1e-9;
        RayCounters counters;
        int found = 0, wrong = 0;
        for (int k = 0; k < 25; ++k) {
            const Vec3d target = c + Vec3d(0.16 * (k % 5 - 2), 0.16 * (k / 5 - 2), 1.0);
            const Vec3d d = target.normalized();
            const Hit outer = rs->accel->intersect(camera_ray(d), counters);
            ASSERT_TRUE(outer.valid()) << D << " " << k;
            const Vec3d n = (outer.precise_position - c).normalized();
            const auto in = refract(d, n, 1.5);
            ASSERT_TRUE(in.has_value());
            const Hit a = rs->accel->intersect(leaving_ray(outer, *in), counters);
            const L ta = first_root(outer.precise_position, *in, c, inner);
            const Vec3d pa = outer.precise_position + *in * double(ta);
            if (!a.valid() || (a.precise_position - pa).length() > tolerance) {
                ++wrong;
                continue;
            }
            const Vec3d m = (a.precise_position - c).normalized();
            const Vec3d out = reflect(*in, m);
            const Hit b = rs->accel->intersect(leaving_ray(a, out), counters);
            const L tb = first_root(a.precise_position, out, c, 1.0);
            const Vec3d pb = a.precise_position + out * double(tb);
            if (!b.valid() || (b.precise_position - pb).length() > tolerance) {
                ++wrong;
                continue;
            }
            ++found;
        }
        EXPECT_EQ(wrong, 0) << "D = " << D;
        EXPECT_EQ(found, 25) << "D = " << D;
    }
}
