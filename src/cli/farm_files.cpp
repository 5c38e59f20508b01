#include "farm_files.h"
#include "json.h"

#include "farm.h"
#include "glint/core/error.h"
#include "glint/core/sha256.h"
#include "glint/image/exr_file.h"
#include "glint/image/output.h"
#include "image/oiio/oiio_module.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace glint::cli {

namespace {

std::string attribute(const ExrImage& image, const std::string& key) {
    const auto it = image.attributes.find(key);
    return it == image.attributes.end() ? "" : it->second;
}

bool is_checkpoint(const std::map<std::string, std::string>& attributes) {
    // Checkpoints before glint:checkpoint existed carried glint:complete and glint:tiles_done.
    return attributes.count("glint:checkpoint") != 0 || attributes.count("glint:tiles_done") != 0;
}

// True if the file's last bytes are `trailer`.
bool ends_with(const std::string& path, const std::string& trailer) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in || in.tellg() < static_cast<std::streamoff>(trailer.size())) return false;
    in.seekg(-static_cast<std::streamoff>(trailer.size()), std::ios::end);
    std::string last(trailer.size(), '\0');
    in.read(last.data(), static_cast<std::streamsize>(last.size()));
    return in && last == trailer;
}

struct Pixel {
    int x = 0, y = 0;
};

// The first pixel of `r`, in row-major order, that one of `others` also holds: where merging `r`
// after them would write a pixel twice.
std::optional<Pixel> first_shared_pixel(const Region& r, const std::vector<Region>& others) {
    std::optional<Pixel> first;
    for (const Region& o : others) {
        const Region both{std::max(r.x0, o.x0), std::max(r.y0, o.y0), std::min(r.x1, o.x1),
                          std::min(r.y1, o.y1)};
        if (both.empty()) continue;
        // The first row any overlap reaches, and in it the leftmost overlap.
        if (!first || both.y0 < first->y || (both.y0 == first->y && both.x0 < first->x))
            first = Pixel{both.x0, both.y0};
    }
    return first;
}

// The first pixel of a width x height frame, in row-major order, in none of `regions` (which do
// not overlap). Which regions cover a row changes only at their top and bottom edges, so one row
// per band between those edges is enough.
std::optional<Pixel> first_uncovered_pixel(int width, int height,
                                           const std::vector<Region>& regions) {
    std::vector<int> edges{0};
    for (const Region& r : regions)
        for (int e : {r.y0, r.y1})
            if (e > 0 && e < height) edges.push_back(e);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (int y : edges) {
        if (y >= height) break;
        std::vector<std::pair<int, int>> spans;
        for (const Region& r : regions)
            if (!r.empty() && r.y0 <= y && y < r.y1) spans.emplace_back(r.x0, r.x1);
        std::sort(spans.begin(), spans.end());
        int x = 0;
        for (const auto& [x0, x1] : spans) {
            if (x0 > x) break;
            x = std::max(x, x1);
        }
        if (x < width) return Pixel{x, y};
    }
    return std::nullopt;
}

bool all_finite(const Film& film) {
    return std::all_of(film.rgb.begin(), film.rgb.end(), [](float v) { return std::isfinite(v); });
}

} // namespace

bool is_complete_output(const std::string& path, int width, int height, const Region& window) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    if (output_kind(path) == OutputKind::exr) {
        try {
            const ExrImage image = read_exr_file(path); // every pixel: a truncated file throws
            return attribute(image, "glint:complete") == "1" && !is_checkpoint(image.attributes) &&
                   image.width == width && image.height == height && image.window == window &&
                   all_finite(image.film);
        } catch (const Error&) {
            return false;
        }
    }
    // The trailer first: a truncated file is known incomplete without decoding it. libjpeg
    // decodes a truncated JPEG with a warning only, padding it with grey, and libpng's error
    // path for a truncated PNG, through OpenImageIO 2.4, leaks. A complete JPEG ends with the
    // EOI marker FF D9 (ITU-T T.81 B.2.1), a complete PNG with the IEND chunk: length 0, "IEND",
    // CRC AE 42 60 82 (ISO/IEC 15948 §11.2.5).
    const std::string ext = lower_extension(path);
    if ((ext == ".jpg" || ext == ".jpeg") && !ends_with(path, "\xFF\xD9")) return false;
    if (ext == ".png" && !ends_with(path, std::string("\0\0\0\0IEND\xAE\x42\x60\x82", 12)))
        return false;
    oiio_module::ImagePixels pixels;
    if (!oiio_functions().read(path, pixels).empty()) return false;
    return pixels.width == window.width() && pixels.height == window.height();
}

std::string content_sha256(const std::vector<std::string>& files) {
    Sha256 all;
    for (const std::string& file : files) {
        std::ifstream in(file, std::ios::binary);
        Sha256 one;
        char buffer[1 << 16];
        while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
            one.update(buffer, static_cast<std::size_t>(in.gcount()));
        all.update(in.bad() || !in.eof() ? std::string("unreadable") : one.hex());
        all.update("\n", 1);
    }
    return all.hex();
}

void write_checkpoint(const std::string& path, const Film& film, const std::string& settings,
                      const Region& window, const std::vector<char>& tiles_done) {
    std::string done;
    for (char d : tiles_done) done += d ? '1' : '0';
    OutputSettings s;
    s.window = window;
    s.checkpoint = true;
    s.metadata = {{"frame_settings", settings}, {"tiles_done", done}};
    write_image(film, path, s);
}

CheckpointStatus read_checkpoint(const std::string& path, const std::string& settings, int width,
                                 int height, const Region& window, Film& film,
                                 std::vector<char>& tiles_done, std::string& problem) {
    ExrImage image;
    try {
        image = read_exr_file(path);
    } catch (const Error& e) {
        problem = e.diagnostics().empty() ? e.what() : e.diagnostics().front().message;
        return CheckpointStatus::corrupt;
    }
    if (!is_checkpoint(image.attributes)) {
        problem = "not a glint checkpoint";
        return CheckpointStatus::corrupt;
    }
    const std::string done = attribute(image, "glint:tiles_done");
    if (done.empty() || done.find_first_not_of("01") != std::string::npos) {
        problem = "its list of finished tiles is damaged";
        return CheckpointStatus::corrupt;
    }
    // The renderer never lets a NaN or Inf into the film; one here means a damaged file, and
    // resuming would carry it into the output.
    if (!all_finite(image.film)) {
        problem = "it holds non-finite pixels";
        return CheckpointStatus::corrupt;
    }
    if (attribute(image, "glint:frame_settings") != settings || image.width != width ||
        image.height != height || !(image.window == window))
        return CheckpointStatus::other_settings;
    film = display_film(image); // this render's frame, which it allocates anyway
    tiles_done.clear();
    for (char c : done) tiles_done.push_back(c == '1' ? 1 : 0);
    return CheckpointStatus::usable;
}

void write_stats(const std::string& path, int frame, int threads, const Region& window, int spp,
                 unsigned seed, double load_s, double build_s, const RenderStats& st,
                 double write_s, double total_s, const std::vector<std::string>& outputs,
                 const BareEmbreeStats* bare, const GeometryCounts* geometry) {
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
      << ",\n  \"nonfinite_samples\": " << st.nonfinite_samples;
    if (geometry)
        j << ",\n  \"geometry\": {\"shapes\": " << geometry->shapes
          << ", \"meshes\": " << geometry->meshes << ", \"definitions\": " << geometry->definitions
          << ", \"instances\": " << geometry->instances << "}";
    if (bare)
        j << ",\n  \"bare_embree\": {\"seconds\": " << bare->seconds
          << ", \"queries\": " << bare->queries
          << ", \"recording_render_seconds\": " << bare->recording_render_s
          << ", \"same_rays\": " << (bare->same_rays ? "true" : "false") << "}";
    j << ",\n  \"peak_memory_bytes\": " << peak_memory_bytes() << ",\n  \"outputs\": [";
    for (std::size_t i = 0; i < outputs.size(); ++i)
        j << (i ? ", " : "") << json_string(outputs[i]);
    j << "]\n}\n";
    write_text_atomically(path, j.str());
}

int run_merge(const std::vector<std::string>& tiles, const std::string& output,
              const std::string& ocio_config, StderrLogger& log) {
    if (tiles.empty()) throw Error(ErrorKind::scene, "glint merge: no tiles given");
    // Every tile is checked, and the frame known to be covered exactly once, before the frame is
    // allocated: its size is what the tiles' headers claim (ExrImage::held says why that matters).
    std::vector<ExrImage> parts;
    std::vector<Region> held; // each tile's pixels in the frame
    std::string settings, scene_sha256;
    std::map<std::string, std::string> cryptomatte;
    for (const std::string& tile : tiles) {
        ExrImage image = read_exr_file(tile);
        if (is_checkpoint(image.attributes))
            throw Error(ErrorKind::scene, "tile \"" + tile +
                                              "\": a checkpoint of an unfinished render, not a "
                                              "complete glint output");
        if (attribute(image, "glint:complete") != "1")
            throw Error(ErrorKind::scene, "tile \"" + tile + "\": not a complete glint output");
        const std::string s = attribute(image, "glint:frame_settings");
        if (parts.empty()) {
            settings = s;
            scene_sha256 = attribute(image, "glint:scene_sha256");
            for (const auto& [key, value] : image.attributes)
                if (key.starts_with("cryptomatte/")) cryptomatte[key] = value;
        } else if (image.width != parts[0].width || image.height != parts[0].height) {
            throw Error(ErrorKind::scene,
                        "tile \"" + tile + "\": belongs to a " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + " frame, not " +
                            std::to_string(parts[0].width) + "x" + std::to_string(parts[0].height));
        } else if (s != settings) {
            throw Error(ErrorKind::scene, "tile \"" + tile +
                                              "\": rendered with other settings (\"" + s +
                                              "\", expected \"" + settings + "\")");
        }
        if (const auto p = first_shared_pixel(image.held, held))
            throw Error(ErrorKind::scene, "tile \"" + tile + "\": overlaps another tile at pixel " +
                                              std::to_string(p->x) + "," + std::to_string(p->y));
        held.push_back(image.held);
        parts.push_back(std::move(image));
    }
    const int width = parts[0].width, height = parts[0].height;
    if (const auto p = first_uncovered_pixel(width, height, held))
        throw Error(ErrorKind::scene, "glint merge: pixel " + std::to_string(p->x) + "," +
                                          std::to_string(p->y) +
                                          " is in no tile (the frame is incomplete)");
    // The frame has the channels of the first tile (colour, alpha and the AOV layers).
    Film frame = display_film(parts[0]);
    for (std::size_t t = 1; t < parts.size(); ++t) {
        const Film& part = parts[t].film;
        const Region& at = parts[t].held;
        for (int y = 0; y < part.height; ++y)
            for (int x = 0; x < part.width; ++x) {
                const int fx = at.x0 + x, fy = at.y0 + y;
                frame.set_pixel(fx, fy, part.pixel(x, y));
                if (!frame.alpha.empty() && !part.alpha.empty())
                    frame.alpha[frame.index(fx, fy)] = part.alpha[part.index(x, y)];
                for (std::size_t l = 0; l < frame.layers.size() && l < part.layers.size(); ++l) {
                    const std::size_t n = frame.layers[l].channels.size();
                    if (part.layers[l].channels.size() == n)
                        std::copy_n(part.layers[l].at(part.width, x, y), n,
                                    frame.layers[l].at(frame.width, fx, fy));
                }
            }
    }
    OutputSettings out;
    out.color.ocio_config = ocio_config;
    out.metadata = {{"frame_settings", settings}};
    out.attributes = cryptomatte; // the tiles' manifests: the same scene, the same names
    if (!scene_sha256.empty()) out.metadata["scene_sha256"] = scene_sha256;
    write_image(frame, output, out);
    log.info("merged " + std::to_string(tiles.size()) + " tiles into " + output);
    return 0;
}

} // namespace glint::cli
