#include "glint/geometry/analytic.h"
#include "glint/geometry/analytic_kernels.h"

#include <cmath>
#include <limits>

namespace glint {

using analytic::plane;
using analytic::sphere;

double intersect_sphere(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r, double tnear,
                        double tfar, bool from_surface, double graze_tolerance) {
    return sphere(o, d, c, r, tnear, tfar, from_surface, graze_tolerance);
}

double intersect_plane(const Vec3d& o, const Vec3d& d, const Vec3d& q, const Vec3d& n, double tnear,
                       double tfar, bool from_surface) {
    return plane(o, d, q, n, tnear, tfar, from_surface);
}

float intersect_sphere_float(const Vec3f& o, const Vec3f& d, const Vec3f& c, float r, float tnear,
                             float tfar, bool from_surface) {
    return sphere(o, d, c, r, tnear, tfar, from_surface);
}

float intersect_plane_float(const Vec3f& o, const Vec3f& d, const Vec3f& q, const Vec3f& n,
                            float tnear, float tfar, bool from_surface) {
    return plane(o, d, q, n, tnear, tfar, from_surface);
}

} // namespace glint
