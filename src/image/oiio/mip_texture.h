#pragma once
// The image texture's MIP-mapped file, written so that a stop is seen within it (issue 17,
// deliverable 2). OpenImageIO 2.4's ImageBufAlgo::make_texture builds the MIP levels and writes
// the tiled file in one call with no way to cancel it: an 8192 x 8192 texture spent about 35 s
// there (`maketx` of the same float image, 2-core machine), during which a SIGTERM or a
// --time-limit waited. This does the same work with OpenImageIO's own pieces, a band of rows at a
// time: ImageBufAlgo::resize (box filter) for each level, and ImageOutput's tiled MIP-level
// writes (AppendMIPLevel), checking the stop before every band. It is compiled into the image
// texture plugin and the tests (not into glint_core, which does not link OpenImageIO).
#include "glint/core/stop.h"

#include <OpenImageIO/imagebuf.h>

#include <functional>
#include <string>

namespace glint {

// Rows per band: four rows of the 64 x 64 tiles. An 8192-wide float RGB band is 24 MiB, so a
// stop waits for at most one band's resize or compression and write.
inline constexpr int k_mip_band_rows = 256;

// Called after each band is written, with the MIP level and the rows of it written so far (the
// tests set a stop at a chosen band).
using MipBandWritten = std::function<void(int level, int rows_written)>;

// Writes `image` (float, 3 channels, its spec's attributes kept: glint:texture_key) to `path` as
// a tiled (64 x 64), ZIP-compressed OpenEXR file with every MIP level down to 1 x 1, each level
// half the one above (rounded down, at least 1) and filtered from it by ImageBufAlgo::resize's
// box filter, with the attributes OpenImageIO's TextureSystem reads from a texture
// (textureformat "Plain Texture", wrapmodes, fovcot), as make_texture writes them. Returns "" on
// success, else OpenImageIO's reason. A stop throws Error(interrupted) before the next band;
// the caller removes the partial file (glint/image/texture_cache.h, write_cache_entry).
std::string write_mip_texture(const OIIO_NAMESPACE::ImageBuf& image, const std::string& path,
                              const StopToken& stop, const MipBandWritten& after_band = {});

} // namespace glint
