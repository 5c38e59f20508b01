// KHR_lights_punctual lights and glTF cameras -> glint lights (IR for the light plugins) and
// CameraDesc, after the placement of the referencing scene shape.
#include "glint/image/colour_config.h"
#include "glint/io/gltf_import.h"
#include "gltf_ir.h"

#include <cmath>

namespace glint {

ir::NodePtr gltf_light_node(const GltfLight& light, const Mat4d& placement,
                            const std::string& file) {
    using namespace gltf;
    // Units (docs/gltf.md "Lights"): glTF gives candela (lm/sr) for point and spot lights and lux
    // (lm/m²) for directional ones (KHR_lights_punctual README, "Light Types"). Hall's diffuse term
    // is k_dr·F_dr·I·cosθ without the Lambertian 1/π, so glint's I = glTF intensity / π makes a
    // white diffuse surface's pixel value its luminance in cd/m² (E·ρ/π).
    const Color intensity = light.color * static_cast<float>(light.intensity / k_pi);
    auto node = ir_map(file);
    Vec3d position, direction;
    placement.multVecMatrix(light.position, position);
    placement.multDirMatrix(light.direction, direction);
    if (direction.length() > 0.0) direction.normalize();
    switch (light.type) {
    case GltfLightType::point:
        ir_set(*node, "type", ir_string("point", file));
        ir_set(*node, "position", ir_vec3(position, file));
        ir_set(*node, "falloff", ir_string("inverse_square", file));
        break;
    case GltfLightType::spot:
        // Full intensity inside innerConeAngle, 0 outside outerConeAngle, the extension's squared
        // linear ramp in cosθ between them (spot `profile: gltf`).
        ir_set(*node, "type", ir_string("spot", file));
        ir_set(*node, "position", ir_vec3(position, file));
        ir_set(*node, "point_at", ir_vec3(position + direction, file));
        ir_set(*node, "radius", ir_number(light.inner_cone * 180.0 / k_pi, file));
        ir_set(*node, "falloff", ir_number(light.outer_cone * 180.0 / k_pi, file));
        ir_set(*node, "inverse_square", ir_bool(true, file));
        ir_set(*node, "profile", ir_string("gltf", file));
        break;
    case GltfLightType::directional:
        // glint's `direction` is the way the light travels, the node's −Z.
        ir_set(*node, "type", ir_string("directional", file));
        ir_set(*node, "direction", ir_vec3(direction, file));
        break;
    }
    ir_set(*node, "intensity", ir_color(intensity, file));
    // KHR_lights_punctual "Light Types": `color` is linear RGB (Rec.709 primaries, as glTF's).
    ir_set(*node, "colorspace", ir_string(k_builtin_lin_rec709, file));
    return node;
}

CameraDesc place_camera(const CameraDesc& camera, const Mat4d& placement) {
    CameraDesc c = camera;
    placement.multVecMatrix(camera.position, c.position);
    placement.multVecMatrix(camera.look_at, c.look_at);
    placement.multDirMatrix(camera.up, c.up);
    if (camera.type == CameraType::orthographic) {
        // The view's height scales with the placement along the camera's up axis.
        Vec3d up = camera.up;
        up.normalize();
        Vec3d placed;
        placement.multDirMatrix(up, placed);
        c.height = camera.height * placed.length();
    }
    return c;
}

} // namespace glint
