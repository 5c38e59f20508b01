// Texture `image`: an image file looked up by (u, v) through OpenImageIO's TextureSystem
// (tiled, MIP-mapped, filtered), after conversion to scene-linear by OpenColorIO. The
// conversion happens once: the file is read, converted with the config's processor from its
// colour space to scene_linear, and written as a linear, MIP-mapped float texture
// (image/oiio/mip_texture.h) into the private texture cache (glint/image/texture_cache.h),
// keyed by a SHA-256 of the file's bytes, the colour space and the config, so a second render
// reuses it (trusted by the recorded hash of its bytes, evicted least recently used past the
// size limit: glint/image/cache_entries.h); without a usable cache, into a private folder
// removed after the render. A stop (CreateContext::stop) is polled during the conversion. Only
// scenes with an image texture touch OpenImageIO's (shared) TextureSystem. Without ray
// differentials lookups use the finest MIP level.
//
// Besides the shape's (u, v), the texture can take its coordinates from the point, as POV-Ray's
// image_map does (reference manual §3.4.7.6 "Image Map", §3.4.7.7 "Bitmap Modifiers"): the
// `projection` of the pattern-space point onto the image's unit square, `once` for one copy,
// and, for POV-Ray's filter and transmit, `channels: filter_transmit`. The formulas were
// measured with POV-Ray 3.7's pigment functions (docs/povray-compat.md "Image maps").
#include "glint/core/error.h"
#include "glint/core/read_failure.h"
#include "glint/core/sha256.h"
#include "glint/image/cache_entries.h"
#include "glint/image/colour_config.h"
#include "glint/image/texture_cache.h"
#include "glint/image/texture_limits.h"
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"
#include "image/oiio/mip_texture.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <tuple>
#include <utility>

namespace OCIO = OCIO_NAMESPACE;
namespace OIIO = OIIO_NAMESPACE;

namespace {

using namespace glint;
namespace fs = std::filesystem;

// The image texture's colour-space keywords (docs/colour.md "Textures"); anything else names a
// colour space, alias or role of the config.
constexpr const char* k_srgb_encoded = "srgb_encoded"; // the config's sRGB texture space, by role
constexpr const char* k_data = "data";                 // non-colour data: never converted

// `auto`: what the file declares (OpenImageIO's oiio:ColorSpace: a space the config knows, or
// OpenImageIO's generic "sRGB"/"Linear"), else integer images are sRGB-encoded and float images
// are in the rendering space.
std::string guess_colorspace(const OIIO::ImageSpec& spec, const OCIO::ConstConfigRcPtr& config) {
    const std::string declared = spec.get_string_attribute("oiio:ColorSpace");
    if (declared == "sRGB") return k_srgb_encoded;
    if (declared == "Linear" || declared == "linear") return OCIO::ROLE_SCENE_LINEAR;
    if (!declared.empty() && config && config->getColorSpace(declared.c_str())) return declared;
    return spec.format.is_floating_point() ? OCIO::ROLE_SCENE_LINEAR : k_srgb_encoded;
}

OCIO::ConstConfigRcPtr read_config(const std::string& path) {
    try {
        return OCIO::Config::CreateFromFile(path.c_str());
    } catch (const OCIO::Exception& e) {
        throw Error(ErrorKind::scene, "OCIO config \"" + path + "\": " + e.what());
    }
}

// The bytes of `path` (the source image or the OCIO config), for the content key; a stop is
// seen per 64 KiB (a 200 MB source takes about 2 s to hash).
void hash_file(Sha256& hash, const fs::path& path, const StopToken& stop) {
    std::ifstream in(path, std::ios::binary);
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        stop.check();
        hash.update(buffer, static_cast<std::size_t>(in.gcount()));
    }
}

// The cache entry `file` was made for `key`: the key its conversion wrote into the file. A file
// put there under that name by anything else (or a damaged one) is not used.
bool entry_holds(const fs::path& file, const std::string& key) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return false;
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) {
        (void)OIIO::geterror(); // not kept for the next, unrelated, OpenImageIO error
        return false;
    }
    const bool ok = in->spec().get_string_attribute("glint:texture_key") == key;
    in->close();
    return ok;
}

// The linear MIP-mapped copy of `source`: its path, and the private folder to remove after the
// render when it could not go into the cache.
struct LinearTexture {
    std::string file;
    fs::path private_folder;
};

// Makes (or finds) the linear MIP-mapped copy of `source`. `alpha`: the file's alpha channel in
// all three bands (coverage data: no colour conversion), 1 where the file has none.
// `gamma` ≠ 1: the file's values v become v^gamma (a power law given instead of a colour space,
// with colorspace `data`).
LinearTexture linear_texture(const fs::path& source, const std::string& colorspace_param,
                             bool alpha, double gamma, const CreateContext& ctx) {
    const std::string& ocio_config = ctx.ocio_config;
    std::vector<std::string>* warnings = ctx.warnings;
    const StopToken never;
    const StopToken& stop = ctx.stop ? *ctx.stop : never;
    stop.check();
    // The colour as stored, not multiplied by alpha: PNG's alpha is straight (PNG specification
    // §6.2), as glTF's base colour is, and POV-Ray 3.7 takes PNG colour without it (measured on an
    // RGBA PNG). OpenImageIO would otherwise premultiply, and in the encoded values at that.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::ImageBuf input(source.string(), 0, 0, nullptr, &config);
    if (!input.init_spec(source.string(), 0, 0))
        throw Error(read_failure_kind(source.string()), "image texture \"" + source.string() +
                                                            "\": cannot be read (" +
                                                            input.geterror() + ")");
    // Checked from the header, before a pixel is decoded (README "Limits").
    const OIIO::ImageSpec& header = input.spec();
    const long long pixels =
        static_cast<long long>(header.width) * header.height * std::max(header.depth, 1);
    if (const std::string problem = texture_size_problem(header.width, header.height, header.depth);
        !problem.empty())
        throw Error(ErrorKind::scene, "image texture \"" + source.string() + "\": " + problem);
    const ColourConfig colours(ocio_config);
    const OCIO::ConstConfigRcPtr ocio = read_config(ocio_config);
    std::string colorspace =
        colorspace_param == "auto" ? guess_colorspace(input.spec(), ocio) : colorspace_param;
    const std::string what = "image texture \"" + source.string() + "\"";
    if (colorspace == k_srgb_encoded) colorspace = colours.srgb_texture_space(what);
    const bool data = alpha || colorspace == k_data;
    if (!data && !ocio->getColorSpace(colorspace.c_str()))
        throw Error(ErrorKind::scene, "OCIO config \"" + ocio_config +
                                          "\": no colour space or role \"" + colorspace +
                                          "\" (the colorspace of " + what + ")");
    // The key is the content: the source's bytes and everything the conversion depends on (a
    // changed file of the same name, size and time is a new entry; README "Texture cache").
    Sha256 hash;
    // The power law only where it is applied (a key of the earlier format otherwise).
    const bool power_law = gamma != 1.0 && !alpha;
    char gamma_text[32] = "";
    if (power_law) std::snprintf(gamma_text, sizeof gamma_text, "gamma %.17g|", gamma);
    hash.update(std::string("glint image texture 4|") + colorspace + (alpha ? "|alpha|" : "|rgb|") +
                gamma_text + colours.rendering_space() + "|" + ocio_config + "|");
    hash_file(hash, ocio_config, stop);
    hash.update("|", 1);
    // --texture-cache-size 0: no cache, asked for, so no warning either.
    const TextureCache cache = ctx.texture_cache_bytes == 0
                                   ? TextureCache{{}, {}}
                                   : texture_cache(ctx.texture_cache_folder);
    // The source's bytes by their hash, recorded per file version in the cache (a render does
    // not reread every texture to find its entry: glint/image/cache_entries.h).
    if (cache.folder.empty())
        hash_file(hash, source, stop);
    else
        hash.update(source_content_hash(cache.folder, source, &stop));
    const std::string key = hash.hex();
    const fs::path cached = cache.folder.empty() ? fs::path() : cache.folder / (key + ".exr");
    // Trusted by the recorded SHA-256 of the entry's bytes, and made for this key.
    if (!cache.folder.empty() && entry_trusted(cached) && entry_holds(cached, key))
        return {cached.string(), {}};

    // --max-memory, asked before the conversion allocates: the decoded float image, its RGB copy
    // and the MIP levels, 30 bytes a pixel at its peak (1.98 GB for an 8192 x 8192 PNG, the
    // whole `glint maketx` process, /usr/bin/time), asked as 32.
    stop.reserve(32 * pixels);
    // Decoding an 8192x8192 PNG takes seconds: OpenImageIO asks this between scanlines, and a
    // true return abandons the read (imagebuf.h, ImageBuf::read's progress_callback).
    const auto stopped = [](void* token, float) {
        return static_cast<const StopToken*>(token)->stopped();
    };
    const bool read =
        input.read(0, 0, true, OIIO::TypeDesc::FLOAT, stopped, const_cast<StopToken*>(&stop));
    stop.check();
    if (!read)
        throw Error(read_failure_kind(source.string()), "image texture \"" + source.string() +
                                                            "\": cannot be read (" +
                                                            input.geterror() + ")");
    OIIO::ImageBuf rgb;
    if (alpha) {
        // The alpha channel (OpenImageIO's spec.alpha_channel: 3 of RGBA, 1 of grey-alpha).
        const int a = input.spec().alpha_channel;
        const float one[3] = {1.0f, 1.0f, 1.0f};
        rgb = a >= 0 ? OIIO::ImageBufAlgo::channels(input, 3, std::vector<int>{a, a, a})
                     : OIIO::ImageBufAlgo::channels(input, 3, std::vector<int>{-1, -1, -1}, one);
    } else {
        // RGB, or a grey image's one channel replicated; alpha is not used.
        const std::vector<int> order =
            input.nchannels() >= 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 0, 0};
        rgb = OIIO::ImageBufAlgo::channels(input, 3, order);
    }
    try {
        OCIO::ConstCPUProcessorRcPtr processor;
        if (!data) {
            processor = ocio->getProcessor(colorspace.c_str(), colours.rendering_space().c_str())
                            ->getDefaultCPUProcessor();
        } else if (power_law) {
            // OCIO's exponent (out = in^gamma per channel, alpha untouched; negatives clamped,
            // as no integer file holds any).
            auto exponent = OCIO::ExponentTransform::Create();
            const double value[4] = {gamma, gamma, gamma, 1.0};
            exponent->setValue(value);
            processor = ocio->getProcessor(exponent)->getDefaultCPUProcessor();
        }
        if (processor) {
            // In bands of rows, so a stop is seen within one band (OCIO has no cancel).
            const OIIO::ImageSpec& spec = rgb.spec();
            constexpr int k_band = 256;
            for (int y = 0; y < spec.height; y += k_band) {
                stop.check();
                const int rows = std::min(k_band, spec.height - y);
                float* first = static_cast<float*>(rgb.localpixels()) +
                               static_cast<std::size_t>(y) * spec.width * 3;
                OCIO::PackedImageDesc desc(first, spec.width, rows, 3);
                processor->apply(desc);
            }
        }
    } catch (const OCIO::Exception& e) {
        throw Error(ErrorKind::scene, "image texture \"" + source.string() + "\": colour space \"" +
                                          colorspace + "\": " + e.what());
    }
    // The key goes into the entry: entry_holds() reads it back before the entry is used.
    rgb.specmod().attribute("glint:texture_key", key);
    // The MIP levels and the tiled file, a band of rows at a time with the stop checked before
    // each (OpenImageIO 2.4's make_texture, which did this before, has no cancel: a stop waited
    // for it, 35 s for an 8192 x 8192 texture; image/oiio/mip_texture.h).
    std::string write_problem;
    const auto make = [&](const std::string& temporary) {
        write_problem = write_mip_texture(rgb, temporary, stop);
        return write_problem.empty(); // a stop throws; the temporary is removed as it passes
    };
    std::string problem = cache.problem;
    if (!cache.folder.empty()) {
        bool written = false;
        try {
            // Under a unique temporary name (random suffix, O_EXCL) and renamed: concurrent
            // renders never see half a file nor write into each other's.
            write_cache_entry(cached, make, what);
            written = true;
        } catch (const Error& e) {
            if (e.kind() == ErrorKind::interrupted) throw;
            (void)OIIO::geterror();
            problem = e.diagnostics().front().message +
                      (write_problem.empty() ? "" : " (" + write_problem + ")");
        }
        if (written) {
            // Recorded (the trust check's hash), then the least recently used entries past the
            // size limit removed, never this one.
            if (record_entry(cached, &stop))
                evict_least_recently_used(
                    cache.folder, texture_cache_limit(cache.folder, ctx.texture_cache_bytes),
                    cached);
            return {cached.string(), {}};
        }
    }
    // No usable cache: converted for this render only (README, "Texture cache").
    const std::string warning =
        problem + "; image textures are converted for this render only (README, \"Texture cache\")";
    // --texture-cache-size 0 asked for it: no warning then.
    if (ctx.texture_cache_bytes != 0 && warnings &&
        std::find(warnings->begin(), warnings->end(), warning) == warnings->end())
        warnings->push_back(warning);
    const fs::path folder = private_texture_folder();
    try {
        write_cache_entry(folder / (key + ".exr"), make, what);
    } catch (const Error& e) {
        std::error_code ec;
        fs::remove_all(folder, ec);
        if (e.kind() == ErrorKind::interrupted) throw;
        throw Error(ErrorKind::output,
                    what + ": cannot convert it (" +
                        (write_problem.empty() ? e.diagnostics().front().message : write_problem) +
                        ")");
    }
    return {(folder / (key + ".exr")).string(), folder};
}

// uv' = T·R·S·(scale·uv), the order and rotation sense of KHR_texture_transform (README,
// "Overview": translation * rotation * scale, rotation [cos r, sin r; −sin r, cos r]).
struct UvTransform {
    float scale = 1.0f, scale_u = 1.0f, scale_v = 1.0f;
    float cos_r = 1.0f, sin_r = 0.0f;
    float offset_u = 0.0f, offset_v = 0.0f;

    std::pair<float, float> apply(float u, float v) const {
        const float x = scale * scale_u * u, y = scale * scale_v * v;
        return {cos_r * x + sin_r * y + offset_u, -sin_r * x + cos_r * y + offset_v};
    }
    // The same without the offset: how a uv step maps to an (s, t) step.
    std::pair<float, float> apply_linear(float du, float dv) const {
        const float x = scale * scale_u * du, y = scale * scale_v * dv;
        return {cos_r * x + sin_r * y, -sin_r * x + cos_r * y};
    }
};

// Where the texture's (u, v) come from: the shape's parameterisation, or the pattern-space point
// projected as POV-Ray's image_map does (map_type 0, 1, 2, 5).
enum class Projection { uv, planar, spherical, cylindrical, torus };

// POV-Ray's image coordinates of the pattern-space point q: u across the image from its left
// edge, v up from its bottom edge, each repeating with period 1 (reference manual §3.4.7.7.2
// "The map_type Option"). Measured with POV-Ray 3.7 pigment functions on an 8 x 4 image, nearest
// and bilinear (docs/povray-compat.md "Image maps"): the angle round the y axis runs from +x
// towards +z; the sphere's v is linear in the latitude; the torus's in the angle round its tube
// of major radius 1, from the inner rim (v = 0) over the outer one (v = 0.5).
std::pair<double, double> project(Projection projection, const Vec3d& q) {
    constexpr double k_two_pi = 6.283185307179586;
    constexpr double k_pi = 3.141592653589793;
    // The angle round y as a fraction of a turn in [0, 1): the image's left edge on +x.
    const auto around_y = [&] {
        const double u = std::atan2(q.z, q.x) / k_two_pi;
        return u < 0.0 ? u + 1.0 : u;
    };
    switch (projection) {
    case Projection::planar:
        return {q.x, q.y};
    case Projection::spherical: {
        const double length = q.length();
        if (length == 0.0) return {0.0, 0.5};
        const double latitude = std::asin(std::clamp(q.y / length, -1.0, 1.0));
        return {around_y(), 0.5 + latitude / k_pi};
    }
    case Projection::cylindrical:
        return {around_y(), q.y};
    case Projection::torus: {
        const double rho = std::hypot(q.x, q.z);
        return {around_y(), (std::atan2(q.y, rho - 1.0) + k_pi) / k_two_pi};
    }
    case Projection::uv:
        break;
    }
    return {0.0, 0.0};
}

// What the texture gives: the colour, the alpha channel in every band, or POV-Ray's filter and
// transmit as (filter, transmit, 0).
enum class Channels { rgb, alpha, filter_transmit };

// The lookups OpenImageIO has no filter for, done here from its nearest-pixel lookups: POV-Ray's
// image_map `interpolate 3`, Keys' cubic convolution with a = -1/2 (Catmull-Rom; Keys, "Cubic
// convolution interpolation for digital image processing", IEEE TASSP 29(6), 1981), and
// `interpolate 4`, "normalized distance": the 2 x 2 pixels around the point weighted by 1/d²
// (both measured: docs/povray-compat.md "Image maps").
enum class Kernel { oiio, catmull_rom, inverse_distance };

// Keys' cubic convolution weight at distance d (a = -1/2).
double keys_weight(double d) {
    d = std::abs(d);
    if (d <= 1.0) return (1.5 * d - 2.5) * d * d + 1.0;
    if (d < 2.0) return ((-0.5 * d + 2.5) * d - 4.0) * d + 2.0;
    return 0.0;
}

struct ImageOptions {
    Kernel kernel = Kernel::oiio;
    Projection projection = Projection::uv;
    bool once = false;
    Channels channels = Channels::rgb;
    double filter_all = 0.0, transmit_all = 0.0;
    Mat4d transform; // pattern space to world, for the projections
    WarpList warps;  // and the warps after it (glint/render/warp.h)
};

class ImageTexture final : public Texture {
  public:
    ImageTexture(const LinearTexture& file, const UvTransform& uv, const Color& tint,
                 OIIO::TextureOpt::Wrap wrap_u, OIIO::TextureOpt::Wrap wrap_v,
                 OIIO::TextureOpt::InterpMode interp, OIIO::TextureOpt::MipMode mip,
                 const ImageOptions& image)
        : m_system(OIIO::TextureSystem::create(true)), m_file(file.file),
          m_private_folder(file.private_folder), m_uv(uv), m_tint(tint),
          m_filtered(mip != OIIO::TextureOpt::MipModeNoMIP && image.projection == Projection::uv &&
                     image.kernel == Kernel::oiio),
          m_image(image), m_space(image.transform, image.warps) {
        // Under `once` both axes clamp: POV-Ray's bilinear lookup next to an edge of a `once`
        // map, also the seam of a sphere or cylinder, does not blend in the opposite edge
        // (measured), as a repeating one does.
        m_options.swrap = image.once ? OIIO::TextureOpt::WrapClamp : wrap_u; // OIIO's s is u
        m_options.twrap = image.once ? OIIO::TextureOpt::WrapClamp : wrap_v; // and t is v
        m_options.interpmode =
            image.kernel == Kernel::oiio ? interp : OIIO::TextureOpt::InterpClosest;
        m_options.mipmode = m_filtered ? mip : OIIO::TextureOpt::MipModeNoMIP;
        if (image.kernel != Kernel::oiio) {
            int resolution[2] = {1, 1};
            m_system->get_texture_info(m_file, 0, OIIO::ustring("resolution"),
                                       OIIO::TypeDesc(OIIO::TypeDesc::INT, 2), resolution);
            m_width = std::max(resolution[0], 1);
            m_height = std::max(resolution[1], 1);
        }
    }
    // OpenImageIO's shared TextureSystem: one tile cache for every image texture of the process
    // (a private one per texture would not share memory, and destroying a private one trips a
    // new/delete size mismatch inside OpenImageIO 2.4 under AddressSanitizer).
    ~ImageTexture() override {
        if (!m_private_folder.empty()) {
            // This render's own conversion: nothing else reads it.
            m_system->invalidate(m_file);
            std::error_code ec;
            fs::remove_all(m_private_folder, ec);
        }
        OIIO::TextureSystem::destroy(m_system);
    }
    ImageTexture(const ImageTexture&) = delete;
    ImageTexture& operator=(const ImageTexture&) = delete;

    Color eval(const TextureContext& c) const override {
        float rgb[3] = {0.0f, 0.0f, 0.0f};
        OIIO::TextureOpt options = m_options; // per call: lookups run on every render thread
        float s = 0.0f, t = 0.0f;
        // The pixel footprint in (s, t): the uv derivatives through the linear part of the uv
        // transform. Zero derivatives (no differentials here) make OIIO read the finest level.
        float dsdx = 0.0f, dtdx = 0.0f, dsdy = 0.0f, dtdy = 0.0f;
        if (m_image.projection == Projection::uv) {
            std::tie(s, t) = m_uv.apply(c.u, c.v);
            if (m_image.once && (s < 0.0f || s > 1.0f || t < 0.0f || t > 1.0f)) return outside();
            if (m_filtered) {
                const auto [sx, tx] = m_uv.apply_linear(c.dudx, c.dvdx);
                const auto [sy, ty] = m_uv.apply_linear(c.dudy, c.dvdy);
                dsdx = sx;
                dtdx = tx;
                dsdy = sy;
                dtdy = ty;
            }
        } else {
            // POV-Ray samples the image at the point only (its anti-aliasing is supersampling).
            const auto [u, v] = project(m_image.projection, m_space(c.position));
            // Outside the unit square (§3.4.7.7.1): for the sphere and the torus never, for the
            // cylinder above or below its one band.
            if (m_image.once && (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0)) return outside();
            s = static_cast<float>(u);
            t = static_cast<float>(1.0 - v); // OIIO's t runs down the image, POV-Ray's v up
        }
        if (m_image.kernel == Kernel::oiio)
            m_system->texture(m_file, options, s, t, dsdx, dtdx, dsdy, dtdy, 3, rgb);
        else
            sample_kernel(options, s, t, rgb);
        if (m_image.channels == Channels::filter_transmit)
            // Measured: filter all F gives filter F; transmit is transmit all T plus 1 - alpha
            // (straight alpha, 1 without a channel), over 1 where both are given.
            return Color(static_cast<float>(m_image.filter_all),
                         static_cast<float>(m_image.transmit_all + (1.0 - rgb[0])), 0.0f);
        return Color(rgb[0], rgb[1], rgb[2]) * m_tint;
    }
    bool uses_uv() const override { return m_image.projection == Projection::uv; }
    bool uses_differentials() const override { return m_filtered; }

  private:
    // The pixel in column i and row `up` counted from the bottom (POV-Ray's v runs up), through
    // OpenImageIO's nearest lookup at its centre, which wraps or clamps as the options say.
    void pixel(OIIO::TextureOpt& options, double i, double up, float out[3]) const {
        const auto s = static_cast<float>((i + 0.5) / m_width);
        const auto t = static_cast<float>(1.0 - (up + 0.5) / m_height);
        m_system->texture(m_file, options, s, t, 0.0f, 0.0f, 0.0f, 0.0f, 3, out);
    }
    void sample_kernel(OIIO::TextureOpt& options, float s, float t, float rgb[3]) const {
        // Pixel centres at whole numbers, rows counted from the bottom: POV-Ray's 2 x 2 block of
        // `interpolate 4` on a row's centre takes the row above as the second (measured).
        const double x = static_cast<double>(s) * m_width - 0.5;
        const double y = (1.0 - static_cast<double>(t)) * m_height - 0.5;
        const double i0 = std::floor(x), j0 = std::floor(y);
        double sum[3] = {0.0, 0.0, 0.0}, total = 0.0;
        float p[3];
        if (m_image.kernel == Kernel::catmull_rom) {
            for (int b = -1; b <= 2; ++b) {
                const double wy = keys_weight(y - (j0 + b));
                for (int a = -1; a <= 2; ++a) {
                    const double w = keys_weight(x - (i0 + a)) * wy;
                    pixel(options, i0 + a, j0 + b, p);
                    for (int c = 0; c < 3; ++c) sum[c] += w * p[c];
                }
            }
            total = 1.0; // the weights of a row sum to 1
        } else {
            for (int b = 0; b <= 1; ++b)
                for (int a = 0; a <= 1; ++a) {
                    const double dx = x - (i0 + a), dy = y - (j0 + b);
                    const double d2 = dx * dx + dy * dy;
                    pixel(options, i0 + a, j0 + b, p);
                    if (d2 == 0.0) { // on a pixel centre: that pixel
                        std::copy(p, p + 3, rgb);
                        return;
                    }
                    for (int c = 0; c < 3; ++c) sum[c] += p[c] / d2;
                    total += 1.0 / d2;
                }
        }
        for (int c = 0; c < 3; ++c) rgb[c] = static_cast<float>(sum[c] / total);
    }

    // Outside a `once` image: POV-Ray's fully transparent white (filter 0, transmit 1).
    Color outside() const {
        return m_image.channels == Channels::filter_transmit ? Color(0.0f, 1.0f, 0.0f)
               : m_image.channels == Channels::alpha         ? Color(0.0f)
                                                             : Color(1.0f);
    }

    OIIO::TextureSystem* m_system;
    OIIO::ustring m_file;
    fs::path m_private_folder; // empty when the file is a cache entry
    UvTransform m_uv;
    Color m_tint;
    bool m_filtered; // MIP-mapped lookups over the pixel footprint (`mipmap`)
    ImageOptions m_image;
    int m_width = 1, m_height = 1; // the image's pixels, for the kernels done here
    PatternSpace m_space;
    OIIO::TextureOpt m_options;
};

const std::vector<ParamSpec> k_params = {
    {"file",
     ParamType::string,
     std::string(""),
     0,
     0,
     "image file (any format OpenImageIO reads), relative to the scene file's folder",
     {},
     false,
     false,
     false,
     false,
     true},
    {"colorspace",
     ParamType::string,
     std::string("auto"),
     0,
     0,
     "colour space of the file: a space, alias or role of the OCIO config; srgb_encoded (the "
     "config's color_picking, else texture_paint role); data (not converted); auto: as the file "
     "declares, else srgb_encoded for integer files and scene_linear for float ones",
     {},
     false,
     false},
    {"scale",
     ParamType::number,
     1.0,
     1e-9,
     1e9,
     "uv are multiplied by this (repeats)",
     {},
     false,
     false},
    {"tint",
     ParamType::color,
     Color(1.0f),
     0.0,
     1e3,
     "the looked-up colour is multiplied by this (glTF baseColorFactor)",
     {},
     false,
     false},
    {"offset_u", ParamType::number, 0.0, -1e9, 1e9, "uv offset, u (KHR_texture_transform)", {}},
    {"offset_v", ParamType::number, 0.0, -1e9, 1e9, "uv offset, v", {}},
    {"rotation",
     ParamType::number,
     0.0,
     -1e6,
     1e6,
     "uv rotation in degrees, counter-clockwise in uv (KHR_texture_transform's sense)",
     {}},
    {"scale_u", ParamType::number, 1.0, -1e9, 1e9, "uv scale, u (after `scale`)", {}},
    {"scale_v", ParamType::number, 1.0, -1e9, 1e9, "uv scale, v (after `scale`)", {}},
    {"wrap",
     ParamType::string,
     std::string("periodic"),
     0,
     0,
     "outside [0, 1]: periodic, clamp, black, mirror (both axes unless wrap_u/wrap_v say "
     "otherwise)",
     {"periodic", "clamp", "black", "mirror"},
     false,
     false},
    {"wrap_u",
     ParamType::string,
     std::string("wrap"),
     0,
     0,
     "u only: periodic, clamp, black, mirror, or wrap (as `wrap`); glTF's sampler wrapS",
     {"wrap", "periodic", "clamp", "black", "mirror"},
     false,
     false},
    {"wrap_v",
     ParamType::string,
     std::string("wrap"),
     0,
     0,
     "v only: periodic, clamp, black, mirror, or wrap (as `wrap`); glTF's sampler wrapT",
     {"wrap", "periodic", "clamp", "black", "mirror"},
     false,
     false},
    {"channels",
     ParamType::string,
     std::string("rgb"),
     0,
     0,
     "rgb; alpha: the alpha channel in every band (1 without one; not colour-converted); "
     "filter_transmit: POV-Ray's (filter, transmit, 0) of the image, filter_all and "
     "transmit_all + 1 - alpha (a povray material's filter_transmit)",
     {"rgb", "alpha", "filter_transmit"},
     false,
     false},
    {"filter_all",
     ParamType::number,
     0.0,
     -1e3,
     1e3,
     "with channels filter_transmit: the filter of every pixel (POV-Ray's filter all)",
     {},
     false,
     false},
    {"transmit_all",
     ParamType::number,
     0.0,
     -1e3,
     1e3,
     "with channels filter_transmit: the transmit of every pixel, added to 1 - alpha (POV-Ray's "
     "transmit all)",
     {},
     false,
     false},
    {"projection",
     ParamType::string,
     std::string("uv"),
     0,
     0,
     "where (u, v) come from: uv (the shape's), or the point in the texture's own space as "
     "POV-Ray's image_map map_type 0, 1, 2, 5: planar (x, y), spherical (round y from +x towards "
     "+z; latitude), cylindrical (round y; y), torus (round y; round the tube of major radius "
     "1); these point-sample the finest level",
     {"uv", "planar", "spherical", "cylindrical", "torus"},
     false,
     false},
    {"once",
     ParamType::boolean,
     false,
     0,
     0,
     "one copy of the image (POV-Ray's once): outside the unit square (planar, uv) or height "
     "(cylindrical) white with transmit 1 (channels filter_transmit: (0, 1, 0); alpha: 0); "
     "lookups clamp at every edge, also the seam of the angular projections",
     {},
     false,
     false},
    {"gamma",
     ParamType::number,
     1.0,
     0.01,
     100.0,
     "power-law decoding: values v of the file become v^gamma (POV-Ray's image_map gamma); "
     "instead of a colour space, so only with colorspace data; 1: none",
     {},
     false,
     false},
    texture_transform_param(),
    texture_warps_param(),
    {"filter",
     ParamType::string,
     std::string("bilinear"),
     0,
     0,
     "closest, bilinear, bicubic (OpenImageIO's); catmull_rom (Keys' cubic convolution, "
     "POV-Ray's interpolate 3), inverse_distance (the 2 x 2 pixels around the point by 1/d², "
     "POV-Ray's interpolate 4): these two on the finest level only",
     {"closest", "bilinear", "bicubic", "catmull_rom", "inverse_distance"},
     false,
     false},
    {"mipmap",
     ParamType::string,
     std::string("anisotropic"),
     0,
     0,
     "filtering over the pixel's footprint (ray differentials) with the MIP levels: "
     "anisotropic (OIIO's elliptical lookup, sharp at grazing angles), trilinear (one "
     "isotropic level pair, blurrier), or none (the finest level only; aliases when minified)",
     {"anisotropic", "trilinear", "none"},
     false,
     false},
};

OIIO::TextureOpt::Wrap wrap_mode(const std::string& w) {
    return w == "clamp"    ? OIIO::TextureOpt::WrapClamp
           : w == "black"  ? OIIO::TextureOpt::WrapBlack
           : w == "mirror" ? OIIO::TextureOpt::WrapMirror
                           : OIIO::TextureOpt::WrapPeriodic;
}

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext& ctx) {
    const std::string& file = p.string("file");
    if (file.empty()) throw Error(ErrorKind::scene, "image texture: key \"file\" is missing");
    fs::path path(file);
    if (path.is_relative() && !ctx.scene_directory.empty())
        path = fs::path(ctx.scene_directory) / path;
    if (!fs::is_regular_file(path))
        throw Error(ErrorKind::missing_file,
                    "image texture \"" + path.string() + "\": does not exist");
    const std::string& w = p.string("wrap");
    const std::string& f = p.string("filter");
    const std::string& mip = p.string("mipmap");
    UvTransform uv;
    uv.scale = static_cast<float>(p.number("scale"));
    uv.scale_u = static_cast<float>(p.number("scale_u"));
    uv.scale_v = static_cast<float>(p.number("scale_v"));
    const double radians = p.number("rotation") * 3.14159265358979323846 / 180.0;
    uv.cos_r = static_cast<float>(std::cos(radians));
    uv.sin_r = static_cast<float>(std::sin(radians));
    uv.offset_u = static_cast<float>(p.number("offset_u"));
    uv.offset_v = static_cast<float>(p.number("offset_v"));
    ImageOptions image;
    image.kernel = f == "catmull_rom"        ? Kernel::catmull_rom
                   : f == "inverse_distance" ? Kernel::inverse_distance
                                             : Kernel::oiio;
    const std::string& projection = p.string("projection");
    image.projection = projection == "planar"        ? Projection::planar
                       : projection == "spherical"   ? Projection::spherical
                       : projection == "cylindrical" ? Projection::cylindrical
                       : projection == "torus"       ? Projection::torus
                                                     : Projection::uv;
    image.once = p.boolean("once");
    const std::string& channels = p.string("channels");
    image.channels = channels == "alpha"             ? Channels::alpha
                     : channels == "filter_transmit" ? Channels::filter_transmit
                                                     : Channels::rgb;
    image.filter_all = p.number("filter_all");
    image.transmit_all = p.number("transmit_all");
    image.transform = p.transform("transform");
    image.warps = p.warps("warps");
    if (!image.warps.empty() && image.projection == Projection::uv)
        throw Error(ErrorKind::scene, "image texture \"" + path.string() +
                                          "\": warps need a projection of the pattern-space "
                                          "point (planar, spherical, cylindrical or torus), "
                                          "not uv");
    const double gamma = p.number("gamma");
    if (gamma != 1.0 && p.string("colorspace") != "data") {
        char text[32];
        std::snprintf(text, sizeof text, "%g", gamma);
        throw Error(ErrorKind::scene, "image texture \"" + path.string() + "\": gamma " + text +
                                          " needs colorspace data (the power law replaces the "
                                          "colour-space conversion)");
    }
    return std::make_unique<ImageTexture>(
        linear_texture(path, p.string("colorspace"), image.channels != Channels::rgb, gamma, ctx),
        uv, p.color("tint"), wrap_mode(p.string("wrap_u") == "wrap" ? w : p.string("wrap_u")),
        wrap_mode(p.string("wrap_v") == "wrap" ? w : p.string("wrap_v")),
        f == "closest"   ? OIIO::TextureOpt::InterpClosest
        : f == "bicubic" ? OIIO::TextureOpt::InterpBicubic
                         : OIIO::TextureOpt::InterpBilinear,
        mip == "anisotropic" ? OIIO::TextureOpt::MipModeAniso
        : mip == "trilinear" ? OIIO::TextureOpt::MipModeTrilinear
                             : OIIO::TextureOpt::MipModeNoMIP,
        image);
}

PluginDescriptor descriptor() {
    return texture_plugin(
        "image",
        "Image file through OpenImageIO's TextureSystem, converted to scene-linear by "
        "OpenColorIO (cached linear MIP-mapped copy).",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
