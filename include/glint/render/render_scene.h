#pragma once
// Everything a render needs, built from a validated SceneDesc: instantiated plugins, committed
// Embree geometry, the camera. Render space is world space shifted so the camera sits at the
// origin, so float precision follows the viewer (architecture: numerics).
#include "glint/accel/accel_scene.h"
#include "glint/plugin/registry.h"
#include "glint/render/camera.h"
#include "glint/scene/scene_desc.h"

#include <memory>
#include <optional>
#include <vector>

namespace glint {

struct RenderScene {
    ImageDesc image;
    QualityDesc quality; // sampling pattern, adaptive supersampling, pixel filter
    Vec3d render_origin;
    std::unique_ptr<Camera> camera;
    std::unique_ptr<AccelScene> accel;
    std::vector<std::unique_ptr<Material>> materials;
    // SceneDesc::materials' names, index for index: what cryptomatte's material ids hash.
    std::vector<std::string> material_names;
    std::vector<std::unique_ptr<Light>> lights;
    std::unique_ptr<Integrator> integrator;
    Color background;
    TexturePtr sky; // replaces the background when set
    std::optional<Fog> fog;
    bool has_transmission = false;
    bool uses_differentials = false; // some material filters textures (ShadingScene)
    std::vector<ContainingSolid> camera_media;
    std::vector<std::string> warnings; // for the log: precision hazards found while committing

    ShadingScene shading() const {
        return ShadingScene{accel.get(),       &materials,    &lights,
                            background,        sky.get(),     fog ? &*fog : nullptr,
                            has_transmission,  render_origin, camera_media,
                            uses_differentials};
    }
};

// Splits shapes into Embree-ready render-space geometry (stage: commit, no rtc calls here).
struct RenderGeometry {
    GeometrySet top;
    std::vector<GeometrySet> prototypes;
    std::vector<InstanceRecord> instances;
    std::vector<std::string> warnings;
};
// `stop`, when given, is polled while shapes are baked (StopToken::check throws).
RenderGeometry build_render_geometry(const SceneDesc& scene, const Vec3d& render_origin,
                                     const StopToken* stop = nullptr);

// The Embree options the scene's quality knobs ask for (build quality, robust, precision).
AccelOptions accel_options_for(const QualityDesc& quality);

// `ocio_config` is the OpenColorIO config that textures convert to scene-linear with.
std::unique_ptr<RenderScene> build_render_scene(const SceneDesc& scene,
                                                const PluginRegistry& registry,
                                                const AccelOptions& options,
                                                const std::string& ocio_config = "");

} // namespace glint
