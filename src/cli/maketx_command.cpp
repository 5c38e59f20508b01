#include "maketx_command.h"

#include "glint/core/error.h"
#include "glint/plugin/registry.h"
#include "image/temporary_file.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace glint::cli {

namespace fs = std::filesystem;

namespace {

// The image texture's parameters: its schema's defaults, the file and the colour space.
ParamValues image_params(const PluginInfo& image, const std::string& file,
                         const std::string& colorspace) {
    ParamValues p;
    for (const ParamSpec& spec : image.params) p.set(spec.name, spec.default_value);
    p.set("file", file);
    p.set("colorspace", colorspace);
    p.mark_given("file");
    p.mark_given("colorspace");
    return p;
}

// Converts `input` the way a render's image texture does (the same plugin, so the same cache
// key) into the cache at `cache_folder` (empty: the user's); `warnings` receives the plugin's
// warnings.
void convert(const PluginInfo& image, const std::string& input, const MaketxRequest& request,
             const StopToken& stop, std::vector<std::string>& warnings,
             const std::string& cache_folder = "") {
    const CreateContext context{{},    fs::current_path().string(), request.ocio_config, &warnings,
                                &stop, request.texture_cache_bytes, cache_folder};
    (void)image.make_texture(image_params(image, input, request.colorspace), context);
}

} // namespace

int run_maketx(const MaketxRequest& request, const StopToken& stop, Logger& log) {
    if (request.inputs.empty())
        throw Error(ErrorKind::scene, "usage: glint maketx IN... [--colorspace CS] [-o FILE]");
    if (!request.output.empty() && request.inputs.size() != 1)
        throw Error(ErrorKind::scene, "glint maketx -o FILE: exactly one input");
    PluginRegistry registry(default_plugin_dirs());
    const PluginInfo* image = registry.find(PluginKind::texture, "image");
    if (!image) throw Error(ErrorKind::scene, "glint maketx: no image texture plugin");
    std::vector<std::string> warnings;
    if (request.output.empty()) {
        for (const std::string& input : request.inputs) {
            stop.check();
            convert(*image, input, request, stop, warnings);
            log.info("converted " + input + " into the texture cache");
        }
        for (const std::string& w : warnings) log.warn(w);
        return 0;
    }
    // -o: converted into a cache of its own (a private temporary folder), whose one entry is
    // then copied to FILE under a temporary name and renamed (no half file under FILE).
    std::string folder = (fs::temp_directory_path() / "glint-maketx-XXXXXX").string();
    if (!::mkdtemp(folder.data()))
        throw Error(ErrorKind::output, "glint maketx: cannot create a temporary folder");
    struct Remove {
        std::string folder;
        ~Remove() {
            std::error_code ec;
            fs::remove_all(folder, ec);
        }
    } remove{folder};
    const fs::path own_cache = fs::path(folder) / "textures";
    MaketxRequest own = request;
    own.texture_cache_bytes = -1;
    convert(*image, request.inputs.front(), own, stop, warnings, own_cache.string());
    for (const std::string& w : warnings) log.warn(w);
    fs::path entry;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(own_cache, ec))
        if (e.is_regular_file() && e.path().extension() == ".exr") entry = e.path();
    if (entry.empty())
        throw Error(ErrorKind::output, "glint maketx: the conversion of " + request.inputs.front() +
                                           " left no texture");
    // Copied under a unique temporary name (image/temporary_file.h) and renamed.
    TemporaryFile out(request.output);
    std::ifstream in(entry, std::ios::binary);
    std::vector<char> buffer(1 << 20);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0)
        out.write_all(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw Error(ErrorKind::output, "glint maketx: cannot read " + entry.string());
    out.commit();
    log.info("wrote " + request.output);
    return 0;
}

} // namespace glint::cli
