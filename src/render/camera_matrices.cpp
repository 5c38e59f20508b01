#include "glint/render/camera_matrices.h"

#include <cmath>

namespace glint {

namespace {

struct ViewFrame {
    Vec3d forward;             // to the view plane's centre (perspective) or along the view
    Vec3d half_right, half_up; // from the centre to the image's right and top edges
};

// The frame Camera (camera.cpp) spans: a pixel at normalised offsets nx, ny in [-1, 1] (left
// to right, bottom to top) looks along forward + nx·half_right + ny·half_up (perspective), or
// starts at the eye plus nx·half_right + ny·half_up (orthographic).
ViewFrame view_frame(const CameraDesc& desc, int width, int height) {
    if (desc.vectors) {
        // POV-Ray's model (docs/scene-format.md "Camera vectors"): half of right and up reach
        // the edges.
        Vec3d f = desc.vectors->direction;
        if (desc.type != CameraType::perspective) f = f.normalized();
        return {f, desc.vectors->right * 0.5, desc.vectors->up * 0.5};
    }
    const Vec3d f = (desc.look_at - desc.position).normalized();
    const Vec3d r = f.cross(desc.up).normalized();
    const Vec3d u = r.cross(f);
    const double half_height = desc.type == CameraType::perspective
                                   ? std::tan(radians(desc.fov_degrees) / 2.0)
                                   : desc.height / 2.0;
    const double aspect = desc.aspect.value_or(static_cast<double>(width) / height);
    return {f, r * (aspect * half_height), u * half_height};
}

} // namespace

CameraMatrices camera_matrices(const CameraDesc& desc, int width, int height) {
    const ViewFrame v = view_frame(desc, width, height);
    const double lr = v.half_right.length(), lu = v.half_up.length(), lf = v.forward.length();
    // Camera to world: the unit axes as rows, then the eye (row vectors, translation last).
    const Vec3d x = v.half_right / lr, y = v.half_up / lu, z = v.forward / lf;
    const Vec3d& o = desc.position;
    const Mat4d camera_to_world(x.x, x.y, x.z, 0, y.x, y.y, y.z, 0, z.x, z.y, z.z, 0, o.x, o.y, o.z,
                                1);
    CameraMatrices m;
    m.world_to_camera = camera_to_world.inverse();
    if (desc.type != CameraType::perspective && desc.type != CameraType::orthographic) return m;
    // Camera (x, y, z) to NDC. A world point eye + a·half_right + b·half_up + c·forward has
    // camera coordinates (a·lr, b·lu, c·lf); its image offsets are nx = a/c, ny = b/c
    // (perspective) or a, b (orthographic), and NDC is u = (1 + nx)/2, v = (1 − ny)/2.
    Mat4d projection;
    if (desc.type == CameraType::perspective) {
        // Homogeneous: [x y z 1]·P = [(kx·x + z)/2, (z − ky·y)/2, 1, z] with kx = lf/lr,
        // ky = lf/lu; dividing by w = z gives u, v (and 1/z, discarded).
        const double kx = lf / lr, ky = lf / lu;
        projection = Mat4d(0.5 * kx, 0, 0, 0, 0, -0.5 * ky, 0, 0, 0.5, 0.5, 0, 1, 0, 0, 1, 0);
    } else {
        projection = Mat4d(0.5 / lr, 0, 0, 0, 0, -0.5 / lu, 0, 0, 0, 0, 1, 0, 0.5, 0.5, 0, 1);
    }
    m.world_to_ndc = m.world_to_camera * projection;
    return m;
}

} // namespace glint
