#include "glint/render/camera_angular.h"

#include <cmath>

namespace glint {

namespace {

// sin(t)/t, 1 at t = 0 (the fisheye's centre, where the turn's axis is undefined).
double sinc(double t) {
    return std::abs(t) < 1e-8 ? 1.0 - t * t / 6.0 : std::sin(t) / t;
}

} // namespace

std::optional<Vec3d> angular_direction(const AngularProjection& p, double x0, double y0) {
    switch (p.type) {
    case CameraType::fisheye: {
        // Measured: the circle's radius is 1/2 in units of |R| across and |U| up, and the
        // angle from D̂ grows linearly with the radius (docs/povray-compat.md).
        const double x = x0 * p.right_length, y = y0 * p.up_length;
        const double r = std::sqrt(x * x + y * y);
        if (r > 0.5) return std::nullopt;
        const double theta = r * p.angle;
        // sin θ·(x, y)/r, written with sinc so that the centre has no 0/0.
        const double s = p.angle * sinc(theta);
        return p.forward * std::cos(theta) + p.right * (x * s) + p.up * (y * s);
    }
    case CameraType::ultra_wide_angle: {
        const double a = x0 * p.angle, b = y0 * p.angle * p.up_length / p.right_length;
        return p.right * std::sin(a) + p.up * std::sin(b) + p.forward * (std::cos(a) * std::cos(b));
    }
    case CameraType::panoramic: {
        const double a = x0 * k_pi, b = y0 * k_pi;
        return (p.right * (p.right_length * std::sin(a)) +
                p.forward * (p.direction_length * std::cos(a))) *
                   std::cos(b) +
               p.up * (p.up_length * std::sin(b));
    }
    case CameraType::spherical: {
        // POV-Ray turns the whole image by 180° when the vectors are right-handed (right × up ·
        // direction < 0), measured: a glint scene exported with such vectors renders rotated by
        // half a turn in POV-Ray 3.7 otherwise, and POV-Ray's own left-handed scenes are
        // unchanged (docs/povray-compat.md "Angular cameras").
        const double turn = p.right.cross(p.up).dot(p.forward) < 0.0 ? -1.0 : 1.0;
        const double a = turn * x0 * p.angle, b = turn * y0 * p.vertical_angle;
        return (p.right * std::sin(a) + p.forward * std::cos(a)) * std::cos(b) + p.up * std::sin(b);
    }
    default:
        return std::nullopt;
    }
}

} // namespace glint
