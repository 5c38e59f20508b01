#pragma once
// The pinhole camera of the course notes (and an orthographic one). Camera space looks down −z
// with the view plane at z = −1: a point (x, y) on it has y = tan(fov/2)·ŷ and x = aspect·y·x̂ for
// normalised image coordinates x̂, ŷ ∈ [−1, 1]. Image coordinates are pixels, (0, 0) at the
// top-left corner, so pixel (c, r)'s centre is (c + 0.5, r + 0.5). The cylinder camera is
// POV-Ray's (glint/render/camera_cylinder.h), and so are the angular ones
// (glint/render/camera_angular.h).
#include "glint/accel/ray.h"
#include "glint/render/camera_angular.h"
#include "glint/render/camera_cylinder.h"
#include "glint/scene/scene_desc.h"

namespace glint {

class Camera {
  public:
    // Rays are generated in render space, whose origin is `render_origin` in world space.
    Camera(const CameraDesc& desc, int width, int height, const Vec3d& render_origin);

    // Whether the projection has a ray at image position (px, py): false outside the fisheye's
    // circle, where POV-Ray leaves the pixel black (camera_angular.h).
    bool sees(double px, double py) const;
    // A ray through image position (px, py) in pixels; direction is unit length. Where sees()
    // is false, the ray along the view direction.
    Ray generate(double px, double py) const;
    // The differentials of generate(px, py)'s ray for image steps of `step` pixels in x and y
    // (Igehy 1999 §3.1; pbrt-v4 §5.2, PerspectiveCamera::GenerateRayDifferential).
    RayDifferential differential(double px, double py, double step) const;

    const Vec3d& forward() const { return m_forward; }
    const Vec3d& right() const { return m_right; }
    const Vec3d& up() const { return m_up; }

  private:
    Ray pinhole(double px, double py) const; // perspective and orthographic
    CameraType m_type;
    Vec3d m_origin; // render space
    Vec3d m_forward, m_right, m_up;
    double m_half_height; // tan(fov/2) for perspective, height/2 for orthographic
    double m_aspect;
    double m_width, m_height;
    CylinderProjection m_cylinder; // CameraType::cylinder only
    AngularProjection m_angular;   // is_angular(m_type) only
};

} // namespace glint
