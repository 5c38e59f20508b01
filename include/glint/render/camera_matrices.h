#pragma once
// The camera as OpenEXR's standard worldToCamera and worldToNDC matrices
// (ImfStandardAttributes.h), for compositors that re-project a render (Nuke's camera from EXR
// metadata, deep or point-cloud tools).
#include "glint/core/math.h"
#include "glint/scene/scene_desc.h"

#include <optional>

namespace glint {

struct CameraMatrices {
    // Row vectors (p' = p · M, Imath's convention, which OpenEXR's M44f attributes use).
    // Camera space: origin at the eye, left-handed, x right, y up, z along the view (points in
    // front have z > 0), the same as RenderMan's.
    Mat4d world_to_camera;
    // NDC: (0, 0) the top-left and (1, 1) the bottom-right corner of the display window, after
    // the division by w that Imath's multVecMatrix does; z is to be discarded. None for the
    // cylinder camera, whose projection no 4×4 matrix expresses.
    std::optional<Mat4d> world_to_ndc;
};

// The matrices of the camera that renders `width`×`height` pixels (camera.cpp's model).
CameraMatrices camera_matrices(const CameraDesc& camera, int width, int height);

} // namespace glint
