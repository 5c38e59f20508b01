#include "farm_files.h"
#include "json.h"

#include "farm.h"
#include "glint/core/error.h"
#include "glint/image/output.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace OIIO = OIIO_NAMESPACE;

namespace glint::cli {

namespace {

// Reads an EXR written by glint into a full-frame film (pixels outside its data window stay 0).
Film read_frame_part(const std::string& path, OIIO::ImageSpec& spec) {
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        throw Error(ErrorKind::missing_file,
                    "\"" + path + "\": cannot be read (" + OIIO::geterror() + ")");
    spec = in->spec();
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw Error(ErrorKind::missing_file,
                    "\"" + path + "\": cannot be read (" + in->geterror() + ")");
    Film film(spec.full_width, spec.full_height);
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            const float* p =
                &pixels[(static_cast<std::size_t>(y) * spec.width + x) * spec.nchannels];
            const int fx = x + spec.x - spec.full_x, fy = y + spec.y - spec.full_y;
            if (fx < 0 || fy < 0 || fx >= film.width || fy >= film.height) continue;
            film.set_pixel(fx, fy,
                           Color(p[0], p[std::min(1, spec.nchannels - 1)],
                                 p[std::min(2, spec.nchannels - 1)]));
        }
    return film;
}

} // namespace

bool is_complete_output(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) return false;
    if (std::filesystem::path(path).extension() != ".exr") return true;
    auto in = OIIO::ImageInput::open(path);
    return in && in->spec().get_string_attribute("glint:complete") == "1";
}

void write_checkpoint(const std::string& path, const Film& film, const std::string& settings,
                      const Region& window, const std::vector<char>& tiles_done) {
    std::string done;
    for (char d : tiles_done) done += d ? '1' : '0';
    OutputSettings s;
    s.window = window;
    s.metadata = {{"frame_settings", settings}, {"tiles_done", done}};
    write_image(film, path, s);
}

bool read_checkpoint(const std::string& path, const std::string& settings, const Region& window,
                     Film& film, std::vector<char>& tiles_done) {
    OIIO::ImageSpec spec;
    film = read_frame_part(path, spec);
    if (spec.get_string_attribute("glint:frame_settings") != settings) return false;
    if (spec.x != window.x0 || spec.y != window.y0 || spec.width != window.width() ||
        spec.height != window.height())
        return false;
    const std::string done = spec.get_string_attribute("glint:tiles_done");
    tiles_done.clear();
    for (char c : done) tiles_done.push_back(c == '1' ? 1 : 0);
    return true;
}

void write_stats(const std::string& path, int frame, int threads, const Region& window, int spp,
                 unsigned seed, double load_s, double build_s, const RenderStats& st,
                 double write_s, double total_s, const std::vector<std::string>& outputs) {
    std::ostringstream j;
    j.precision(6);
    j << "{\n  \"version\": \"" GLINT_VERSION_STRING "\",\n  \"frame\": " << frame
      << ",\n  \"seed\": " << seed << ",\n  \"threads\": " << threads << ",\n  \"region\": ["
      << window.x0 << ", " << window.y0 << ", " << window.x1 << ", " << window.y1
      << "],\n  \"samples_per_pixel\": " << spp << ",\n  \"seconds\": {\"load\": " << load_s
      << ", \"build\": " << build_s << ", \"render\": " << st.seconds << ", \"write\": " << write_s
      << ", \"total\": " << total_s << "}"
      << ",\n  \"rays\": {\"camera\": " << st.rays.camera << ", \"shadow\": " << st.rays.shadow
      << ", \"secondary\": " << st.rays.secondary << ", \"invalid\": " << st.rays.invalid << "}"
      << ",\n  \"nonfinite_samples\": " << st.nonfinite_samples
      << ",\n  \"peak_memory_bytes\": " << peak_memory_bytes() << ",\n  \"outputs\": [";
    for (std::size_t i = 0; i < outputs.size(); ++i)
        j << (i ? ", " : "") << json_string(outputs[i]);
    j << "]\n}\n";
    write_text_atomically(path, j.str());
}

int run_merge(const std::vector<std::string>& tiles, const std::string& output,
              const std::string& ocio_config, StderrLogger& log) {
    if (tiles.empty()) throw Error(ErrorKind::scene, "glint merge: no tiles given");
    Film frame;
    std::vector<int> coverage;
    std::string settings;
    for (const std::string& tile : tiles) {
        OIIO::ImageSpec spec;
        const Film part = read_frame_part(tile, spec);
        if (spec.get_string_attribute("glint:complete") != "1")
            throw Error(ErrorKind::scene, "tile \"" + tile + "\": not a complete glint output");
        const std::string s = spec.get_string_attribute("glint:frame_settings");
        if (frame.width == 0) {
            frame = Film(part.width, part.height);
            coverage.assign(static_cast<std::size_t>(part.width) * part.height, 0);
            settings = s;
        } else if (part.width != frame.width || part.height != frame.height) {
            throw Error(ErrorKind::scene,
                        "tile \"" + tile + "\": belongs to a " + std::to_string(part.width) + "x" +
                            std::to_string(part.height) + " frame, not " +
                            std::to_string(frame.width) + "x" + std::to_string(frame.height));
        } else if (s != settings) {
            throw Error(ErrorKind::scene, "tile \"" + tile +
                                              "\": rendered with other settings (\"" + s +
                                              "\", expected \"" + settings + "\")");
        }
        for (int y = spec.y; y < spec.y + spec.height; ++y)
            for (int x = spec.x; x < spec.x + spec.width; ++x) {
                int& c = coverage[static_cast<std::size_t>(y) * frame.width + x];
                if (++c > 1)
                    throw Error(ErrorKind::scene, "tile \"" + tile +
                                                      "\": overlaps another tile at pixel " +
                                                      std::to_string(x) + "," + std::to_string(y));
                frame.set_pixel(x, y, part.pixel(x, y));
            }
    }
    for (std::size_t i = 0; i < coverage.size(); ++i)
        if (coverage[i] == 0)
            throw Error(ErrorKind::scene, "glint merge: pixel " + std::to_string(i % frame.width) +
                                              "," + std::to_string(i / frame.width) +
                                              " is in no tile (the frame is incomplete)");
    OutputSettings out;
    out.color.ocio_config = ocio_config;
    out.metadata = {{"frame_settings", settings}};
    write_image(frame, output, out);
    log.info("merged " + std::to_string(tiles.size()) + " tiles into " + output);
    return 0;
}

} // namespace glint::cli
