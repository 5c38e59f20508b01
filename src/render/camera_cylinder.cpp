#include "glint/render/camera_cylinder.h"

#include <cmath>

namespace glint {

CylinderRay cylinder_ray(const CylinderProjection& p, double x0, double y0) {
    // The angle runs across the image (types 1, 3: x0 around the vertical axis Û) or down it
    // (types 2, 4: y0 around the horizontal axis R̂); the other offset is linear.
    const bool vertical_axis = p.type == 1 || p.type == 3;
    const double a = (vertical_axis ? x0 : y0) * p.angle;
    const double c = std::cos(a), s = std::sin(a);
    const Vec3d& turn = vertical_axis ? p.right : p.up;  // the direction turns towards it
    const Vec3d& along = vertical_axis ? p.up : p.right; // the cylinder's axis
    const double linear = vertical_axis ? y0 * p.up_length : x0 * p.right_length;
    const double dlinear = vertical_axis ? p.up_length : p.right_length;
    CylinderRay r;
    r.direction = p.forward * c + turn * s;
    const Vec3d dturn = (turn * c - p.forward * s) * p.angle; // d direction / d(angle offset)
    Vec3d dturn_x(0.0), dturn_y(0.0), dlin_x(0.0), dlin_y(0.0);
    (vertical_axis ? dturn_x : dturn_y) = dturn;
    (vertical_axis ? dlin_y : dlin_x) = along * dlinear;
    r.ddirection_dx = dturn_x;
    r.ddirection_dy = dturn_y;
    r.offset = Vec3d(0.0);
    r.doffset_dx = r.doffset_dy = Vec3d(0.0);
    if (p.type <= 2) {
        // Fixed viewpoint: the linear offset tilts the ray (a point on the unit cylinder).
        r.direction += along * linear;
        r.ddirection_dx += dlin_x;
        r.ddirection_dy += dlin_y;
    } else {
        // Moving viewpoint: the linear offset moves the eye along the axis.
        r.offset = along * linear;
        r.doffset_dx = dlin_x;
        r.doffset_dy = dlin_y;
    }
    return r;
}

} // namespace glint
