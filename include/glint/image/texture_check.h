#pragma once
// `glint check`'s look at the image textures of a scene: what `render` would refuse before it
// decodes a texture, found without decoding or converting one (README "What `glint check`
// checks, and what it does not").
#include "glint/scene/scene_desc.h"

namespace glint {

class StopToken;

// Every `image` texture of the scene's materials, lights and sky (textures of textures and the
// entries of colour maps and layers too), in the order render builds them: a file that does not
// exist (exit 3), whose header OpenImageIO cannot read (exit 2, or 3 when it cannot be opened:
// core/read_failure.h), or past the pixel limit (exit 2). Throws Error with every problem, each
// at the texture's file:line:col and with render's message; its kind is that of the first, the
// one render would stop at. The headers are read through glint_oiio.so, loaded only when the
// scene has an image texture.
void check_image_textures(const SceneDesc& scene, const StopToken* stop = nullptr);

} // namespace glint
