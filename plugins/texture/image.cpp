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
#include "glint/core/error.h"
#include "glint/core/read_failure.h"
#include "glint/core/sha256.h"
#include "glint/image/cache_entries.h"
#include "glint/image/colour_config.h"
#include "glint/image/texture_cache.h"
#include "glint/image/texture_limits.h"
#include "glint/plugin/plugin_abi.h"
#include "image/oiio/mip_texture.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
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
LinearTexture linear_texture(const fs::path& source, const std::string& colorspace_param,
                             bool alpha, const CreateContext& ctx) {
    const std::string& ocio_config = ctx.ocio_config;
    std::vector<std::string>* warnings = ctx.warnings;
    const StopToken never;
    const StopToken& stop = ctx.stop ? *ctx.stop : never;
    stop.check();
    OIIO::ImageBuf input(source.string());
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
    hash.update(std::string("glint image texture 3|") + colorspace + (alpha ? "|alpha|" : "|rgb|") +
                colours.rendering_space() + "|" + ocio_config + "|");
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
        if (!data) {
            auto processor =
                ocio->getProcessor(colorspace.c_str(), colours.rendering_space().c_str())
                    ->getDefaultCPUProcessor();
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

class ImageTexture final : public Texture {
  public:
    ImageTexture(const LinearTexture& file, const UvTransform& uv, const Color& tint,
                 OIIO::TextureOpt::Wrap wrap_u, OIIO::TextureOpt::Wrap wrap_v,
                 OIIO::TextureOpt::InterpMode interp, OIIO::TextureOpt::MipMode mip)
        : m_system(OIIO::TextureSystem::create(true)), m_file(file.file),
          m_private_folder(file.private_folder), m_uv(uv), m_tint(tint),
          m_filtered(mip != OIIO::TextureOpt::MipModeNoMIP) {
        m_options.swrap = wrap_u; // OIIO's s is u, t is v
        m_options.twrap = wrap_v;
        m_options.interpmode = interp;
        m_options.mipmode = mip;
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
        const auto [s, t] = m_uv.apply(c.u, c.v);
        // The pixel footprint in (s, t): the uv derivatives through the linear part of the uv
        // transform. Zero derivatives (no differentials here) make OIIO read the finest level.
        float dsdx = 0.0f, dtdx = 0.0f, dsdy = 0.0f, dtdy = 0.0f;
        if (m_filtered) {
            const auto [sx, tx] = m_uv.apply_linear(c.dudx, c.dvdx);
            const auto [sy, ty] = m_uv.apply_linear(c.dudy, c.dvdy);
            dsdx = sx;
            dtdx = tx;
            dsdy = sy;
            dtdy = ty;
        }
        m_system->texture(m_file, options, s, t, dsdx, dtdx, dsdy, dtdy, 3, rgb);
        return Color(rgb[0], rgb[1], rgb[2]) * m_tint;
    }
    bool uses_differentials() const override { return m_filtered; }

  private:
    OIIO::TextureSystem* m_system;
    OIIO::ustring m_file;
    fs::path m_private_folder; // empty when the file is a cache entry
    UvTransform m_uv;
    Color m_tint;
    bool m_filtered; // MIP-mapped lookups over the pixel footprint (`mipmap`)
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
     "rgb, or alpha: the alpha channel in every band (1 without one; not colour-converted)",
     {"rgb", "alpha"},
     false,
     false},
    {"filter",
     ParamType::string,
     std::string("bilinear"),
     0,
     0,
     "closest, bilinear, bicubic",
     {"closest", "bilinear", "bicubic"},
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
    return std::make_unique<ImageTexture>(
        linear_texture(path, p.string("colorspace"), p.string("channels") == "alpha", ctx), uv,
        p.color("tint"), wrap_mode(p.string("wrap_u") == "wrap" ? w : p.string("wrap_u")),
        wrap_mode(p.string("wrap_v") == "wrap" ? w : p.string("wrap_v")),
        f == "closest"   ? OIIO::TextureOpt::InterpClosest
        : f == "bicubic" ? OIIO::TextureOpt::InterpBicubic
                         : OIIO::TextureOpt::InterpBilinear,
        mip == "anisotropic" ? OIIO::TextureOpt::MipModeAniso
        : mip == "trilinear" ? OIIO::TextureOpt::MipModeTrilinear
                             : OIIO::TextureOpt::MipModeNoMIP);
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
