#pragma once
// Expected values computed independently of the code under test (issue 17, deliverable 7): a
// pinhole camera written from docs/scene-format.md "Camera" conventions, and ray hits on
// spheres and planes from the textbook equations in long double. The tests that compare
// renders with closed forms used glint's own Camera::generate, intersect_sphere (its
// cancellation-free root) and intersect_plane for their expectations, so a bug there would
// have moved the expectation with the render.
#include "glint/core/math.h"
#include "glint/scene/scene_desc.h"

#include <array>
#include <cmath>
#include <limits>

namespace glint::test {

struct ReferenceRay {
    Vec3d origin, direction; // direction of unit length
};

// The perspective camera of `desc` (position, look_at, up, vertical fov; aspect the image's
// unless given) for a width × height image: forward = normalise(look_at − position), right =
// normalise(forward × up), image up = right × forward; the view plane at distance 1 spans
// ±tan(fov/2) vertically and aspect times that horizontally; pixel row 0 is the top. Rays start
// at the position less `render_origin` (glint renders relative to a chosen origin, the camera's
// position by default, as its Camera does).
class ReferenceCamera {
  public:
    ReferenceCamera(const CameraDesc& desc, int width, int height,
                    const Vec3d& render_origin = Vec3d(0.0))
        : m_origin(desc.position - render_origin), m_width(width), m_height(height) {
        using L = long double;
        const L fx = desc.look_at.x - desc.position.x, fy = desc.look_at.y - desc.position.y,
                fz = desc.look_at.z - desc.position.z;
        const L fl = std::sqrt(fx * fx + fy * fy + fz * fz);
        m_forward = {fx / fl, fy / fl, fz / fl};
        const L ux = desc.up.x, uy = desc.up.y, uz = desc.up.z;
        L rx = m_forward[1] * uz - m_forward[2] * uy, ry = m_forward[2] * ux - m_forward[0] * uz,
          rz = m_forward[0] * uy - m_forward[1] * ux;
        const L rl = std::sqrt(rx * rx + ry * ry + rz * rz);
        m_right = {rx / rl, ry / rl, rz / rl};
        m_up = {m_right[1] * m_forward[2] - m_right[2] * m_forward[1],
                m_right[2] * m_forward[0] - m_right[0] * m_forward[2],
                m_right[0] * m_forward[1] - m_right[1] * m_forward[0]};
        m_tan_half =
            std::tan(static_cast<L>(desc.fov_degrees) * 3.14159265358979323846264338L / 360.0L);
        m_aspect = desc.aspect ? static_cast<L>(*desc.aspect)
                               : static_cast<L>(width) / static_cast<L>(height);
    }

    // The ray through the image point (px, py) in pixels: (x + 0.5, y + 0.5) is pixel x, y's
    // centre.
    ReferenceRay ray(double px, double py) const {
        using L = long double;
        const L u = (2.0L * px / m_width - 1.0L) * m_aspect * m_tan_half;
        const L v = (1.0L - 2.0L * py / m_height) * m_tan_half;
        L d[3];
        for (int i = 0; i < 3; ++i) d[i] = m_forward[i] + u * m_right[i] + v * m_up[i];
        const L l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        return {m_origin, Vec3d(static_cast<double>(d[0] / l), static_cast<double>(d[1] / l),
                                static_cast<double>(d[2] / l))};
    }

  private:
    Vec3d m_origin;
    int m_width, m_height;
    std::array<long double, 3> m_forward{}, m_right{}, m_up{};
    long double m_tan_half = 1, m_aspect = 1;
};

// The nearest t in (t_min, t_max) where o + t·d meets the sphere |p − c| = r: the roots of
// (d·d)t² + 2(d·(o − c))t + |o − c|² − r² = 0 by the quadratic formula in long double;
// infinity when there is none.
inline double reference_sphere_hit(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r,
                                   double t_min, double t_max) {
    using L = long double;
    const L ox = L(o.x) - c.x, oy = L(o.y) - c.y, oz = L(o.z) - c.z;
    const L a = L(d.x) * d.x + L(d.y) * d.y + L(d.z) * d.z;
    const L b = L(d.x) * ox + L(d.y) * oy + L(d.z) * oz;
    const L k = ox * ox + oy * oy + oz * oz - L(r) * r;
    const L disc = b * b - a * k;
    if (disc < 0) return std::numeric_limits<double>::infinity();
    const L s = std::sqrt(disc);
    for (const L t : {(-b - s) / a, (-b + s) / a})
        if (t > t_min && t < t_max) return static_cast<double>(t);
    return std::numeric_limits<double>::infinity();
}

// The t in (t_min, t_max) where o + t·d meets the plane through `point` with normal `n`:
// t = (point − o)·n / (d·n) in long double; infinity when parallel or outside.
inline double reference_plane_hit(const Vec3d& o, const Vec3d& d, const Vec3d& point,
                                  const Vec3d& n, double t_min, double t_max) {
    using L = long double;
    const L dn = L(d.x) * n.x + L(d.y) * n.y + L(d.z) * n.z;
    if (dn == 0) return std::numeric_limits<double>::infinity();
    const L t =
        ((L(point.x) - o.x) * n.x + (L(point.y) - o.y) * n.y + (L(point.z) - o.z) * n.z) / dn;
    return t > t_min && t < t_max ? static_cast<double>(t)
                                  : std::numeric_limits<double>::infinity();
}

} // namespace glint::test
