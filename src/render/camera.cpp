#include "glint/render/camera.h"

#include <cmath>
#include <optional>

namespace glint {

Camera::Camera(const CameraDesc& desc, int width, int height, const Vec3d& render_origin)
    : m_type(desc.type), m_origin(desc.position - render_origin), m_width(width), m_height(height) {
    // Orthonormal basis from position / look_at / up (right-handed, camera looks down −z).
    m_forward = (desc.look_at - desc.position).normalized();
    m_right = m_forward.cross(desc.up).normalized();
    m_up = m_right.cross(m_forward);
    m_aspect = desc.aspect.value_or(static_cast<double>(width) / static_cast<double>(height));
    if (desc.vectors) {
        // POV-Ray's model (povray-3.7.md §1): the vectors span the whole image, so the image's
        // aspect ratio is not applied; half of right and up reach the edges.
        m_forward = desc.vectors->direction;
        m_right = desc.vectors->right * 0.5;
        m_up = desc.vectors->up * 0.5;
        m_aspect = 1.0;
        m_half_height = 1.0;
        if (m_type == CameraType::orthographic) m_forward = m_forward.normalized();
        if (m_type == CameraType::cylinder) {
            m_cylinder.right_length = desc.vectors->right.length();
            m_cylinder.up_length = desc.vectors->up.length();
            m_cylinder.forward = desc.vectors->direction.normalized();
            m_cylinder.right = desc.vectors->right / m_cylinder.right_length;
            m_cylinder.up = desc.vectors->up / m_cylinder.up_length;
        }
        m_angular.direction_length = desc.vectors->direction.length();
        m_angular.right_length = desc.vectors->right.length();
        m_angular.up_length = desc.vectors->up.length();
        m_angular.forward = desc.vectors->direction / m_angular.direction_length;
        m_angular.right = desc.vectors->right / m_angular.right_length;
        m_angular.up = desc.vectors->up / m_angular.up_length;
    } else {
        m_half_height = desc.type == CameraType::perspective
                            ? std::tan(radians(desc.fov_degrees) / 2.0)
                            : desc.height / 2.0;
        // A cylinder camera without vectors (validation refuses one; a CameraDesc built in
        // code) uses the look_at basis with up 1 and right `aspect` long.
        m_cylinder.forward = m_forward;
        m_cylinder.right = m_right;
        m_cylinder.up = m_up;
        m_cylinder.right_length = m_aspect;
        m_angular.forward = m_forward;
        m_angular.right = m_right;
        m_angular.up = m_up;
        m_angular.right_length = m_aspect;
    }
    m_angular.type = m_type;
    m_angular.angle = radians(desc.angle_degrees);
    m_angular.vertical_angle = radians(desc.vertical_angle_degrees);
    m_cylinder.type = desc.cylinder;
    m_cylinder.angle = radians(desc.angle_degrees);
}

namespace {

// A cylinder ray (camera_cylinder.h) at pixel position (px, py) of a width × height image.
CylinderRay cylinder_at(const CylinderProjection& p, double px, double py, double width,
                        double height) {
    return cylinder_ray(p, px / width - 0.5, 0.5 - py / height);
}

// The angular projection's offsets (camera_angular.h) of pixel position (px, py).
double offset_x(double px, double width) {
    return px / width - 0.5;
}
double offset_y(double py, double height) {
    return 0.5 - py / height;
}

} // namespace

bool Camera::sees(double px, double py) const {
    if (!is_angular(m_type)) return true;
    return angular_direction(m_angular, offset_x(px, m_width), offset_y(py, m_height)).has_value();
}

Ray Camera::generate(double px, double py) const {
    Ray ray;
    ray.has_precise = true;
    if (is_angular(m_type)) {
        const auto d = angular_direction(m_angular, offset_x(px, m_width), offset_y(py, m_height));
        ray.precise_origin = m_origin;
        ray.precise_direction = d ? d->normalized() : m_angular.forward;
        ray.origin = to_float(ray.precise_origin);
        ray.direction = to_float(ray.precise_direction);
        return ray;
    }
    if (m_type == CameraType::cylinder) {
        const CylinderRay c = cylinder_at(m_cylinder, px, py, m_width, m_height);
        ray.precise_origin = m_origin + c.offset;
        ray.precise_direction = c.direction.normalized();
        ray.origin = to_float(ray.precise_origin);
        ray.direction = to_float(ray.precise_direction);
        return ray;
    }
    return pinhole(px, py);
}

Ray Camera::pinhole(double px, double py) const {
    const double ndc_x = 2.0 * px / m_width - 1.0;  // −1 at the left edge, +1 at the right
    const double ndc_y = 1.0 - 2.0 * py / m_height; // +1 at the top edge, −1 at the bottom
    const double y = m_half_height * ndc_y;
    const double x = m_aspect * m_half_height * ndc_x;
    Ray ray;
    ray.has_precise = true;
    if (m_type == CameraType::perspective) {
        ray.precise_origin = m_origin;
        ray.precise_direction = (m_right * x + m_up * y + m_forward).normalized();
        ray.origin = to_float(ray.precise_origin);
        ray.direction = to_float(ray.precise_direction);
    } else {
        ray.precise_origin = m_origin + m_right * x + m_up * y;
        ray.precise_direction = m_forward;
        ray.origin = to_float(ray.precise_origin);
        ray.direction = to_float(ray.precise_direction);
    }
    return ray;
}

} // namespace glint

namespace glint {

RayDifferential Camera::differential(double px, double py, double step) const {
    // generate() maps a pixel step to a step of 2·aspect·h/width along right and of 2·h/height
    // down along up on the view plane (h = m_half_height).
    const Vec3d along_x = m_right * (2.0 * m_aspect * m_half_height / m_width * step);
    const Vec3d along_y = m_up * (-2.0 * m_half_height / m_height * step);
    RayDifferential rd;
    if (m_type == CameraType::cylinder) {
        // x0 = px/width − 1/2 and y0 = 1/2 − py/height; the direction's normalisation as below.
        const CylinderRay c = cylinder_at(m_cylinder, px, py, m_width, m_height);
        const double sx = step / m_width, sy = -step / m_height;
        rd.dodx = c.doffset_dx * sx;
        rd.dody = c.doffset_dy * sy;
        const double len = c.direction.length();
        const Vec3d unit = c.direction / len;
        const Vec3d ddx = c.ddirection_dx * sx, ddy = c.ddirection_dy * sy;
        rd.dddx = (ddx - unit * unit.dot(ddx)) / len;
        rd.dddy = (ddy - unit * unit.dot(ddy)) / len;
        return rd;
    }
    if (is_angular(m_type)) {
        // Central differences of the unit direction (camera_angular.h's formulas are smooth
        // inside the projection; h = 1e-6 of the image leaves an error of order h² ≈ 1e-12),
        // one-sided at the fisheye circle's rim.
        const double x0 = offset_x(px, m_width), y0 = offset_y(py, m_height), h = 1e-6;
        auto unit = [&](double x, double y) -> std::optional<Vec3d> {
            const auto d = angular_direction(m_angular, x, y);
            if (!d) return std::nullopt;
            return d->normalized();
        };
        // d(unit direction)/d(offset) along (ex, ey).
        auto derivative = [&](double ex, double ey) {
            const auto plus = unit(x0 + h * ex, y0 + h * ey);
            const auto minus = unit(x0 - h * ex, y0 - h * ey);
            const auto centre = unit(x0, y0);
            if (plus && minus) return (*plus - *minus) / (2.0 * h);
            if (plus && centre) return (*plus - *centre) / h;
            if (minus && centre) return (*centre - *minus) / h;
            return Vec3d(0.0);
        };
        rd.dodx = rd.dody = Vec3d(0.0);
        rd.dddx = derivative(1.0, 0.0) * (step / m_width);
        rd.dddy = derivative(0.0, 1.0) * (-step / m_height);
        return rd;
    }
    if (m_type != CameraType::perspective) {
        rd.dodx = along_x;
        rd.dody = along_y;
        rd.dddx = rd.dddy = Vec3d(0.0);
        return rd;
    }
    // The direction is D/|D| with D = right·x + up·y + forward; d(D/|D|) = (dD − (D̂·dD)·D̂)/|D|
    // (Igehy 1999 §3.1, the normalisation's derivative).
    const double ndc_x = 2.0 * px / m_width - 1.0, ndc_y = 1.0 - 2.0 * py / m_height;
    const Vec3d dir =
        m_right * (m_aspect * m_half_height * ndc_x) + m_up * (m_half_height * ndc_y) + m_forward;
    const double len = dir.length();
    const Vec3d unit = dir / len;
    rd.dodx = rd.dody = Vec3d(0.0);
    rd.dddx = (along_x - unit * unit.dot(along_x)) / len;
    rd.dddy = (along_y - unit * unit.dot(along_y)) / len;
    return rd;
}

} // namespace glint
