#include "render_command.h"

#include "limit_watchdog.h"

#include "command_support.h"
#include "exit_codes.h"
#include "farm.h"
#include "farm_files.h"
#include "input_guard.h"
#include "options.h"
#include "stderr_logger.h"

#include "glint/core/install_paths.h"
#include "glint/core/stop.h"
#include "glint/image/colour_config.h"
#include "glint/image/cryptomatte.h"
#include "glint/image/output.h"
#include "glint/image/texture_check.h"
#include "glint/image/working_space.h"
#include "glint/plugin/instantiate.h"
#include "glint/plugin/registry.h"
#include "glint/render/camera_matrices.h"
#include "glint/render/renderer.h"
#include "glint/scene/image_overrides.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <optional>
#include <pwd.h>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace glint::cli {
namespace {

// The EXR header attributes of the scene's cryptomatte AOVs: each type's name, hash,
// conversion and the manifest of every name it can hold (docs/aovs.md "Cryptomatte").
std::map<std::string, std::string> cryptomatte_metadata(const SceneDesc& scene) {
    std::map<std::string, std::string> out;
    for (Aov aov : scene.image.aovs) {
        if (!is_cryptomatte_aov(aov)) continue;
        std::vector<std::string> names;
        if (aov == Aov::crypto_object)
            for (std::uint32_t i = 0; i < scene.shapes.size(); ++i)
                names.push_back(cryptomatte_object_name(i));
        else
            for (std::uint32_t i = 0; i < scene.materials.size(); ++i)
                names.push_back(cryptomatte_material_name(scene.materials[i].name, i));
        out.merge(cryptomatte_attributes(cryptomatte_type(aov), names));
    }
    return out;
}

std::string default_output(const std::string& scene) {
    return std::filesystem::path(scene).stem().string() + ".exr";
}

std::string format_count(std::uint64_t n) {
    std::ostringstream s;
    s << n;
    return s.str();
}

// "3 non-finite samples discarded, first at pixel (x, y)" (x = column, y = row from the top).
std::string nonfinite_report(const RenderStats& st) {
    return format_count(st.nonfinite_samples) + " non-finite sample" +
           (st.nonfinite_samples == 1 ? "" : "s") + " discarded, first at pixel (" +
           std::to_string(st.first_nonfinite_x) + ", " + std::to_string(st.first_nonfinite_y) + ")";
}

// OpenEXR's standard attributes for a frame rendered now by this user (ImfStandardAttributes.h):
// the animation's rate, the camera, the local date and its offset from UTC, the owner.
StandardAttributes standard_attributes(const CameraDesc& camera, double fps, int width,
                                       int height) {
    StandardAttributes a;
    a.frames_per_second = fps;
    const CameraMatrices m = camera_matrices(camera, width, height);
    a.world_to_camera = m.world_to_camera;
    a.world_to_ndc = m.world_to_ndc;
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    if (localtime_r(&now, &local)) {
        char date[32];
        std::strftime(date, sizeof date, "%Y:%m:%d %H:%M:%S", &local);
        a.cap_date = date;
        a.utc_offset = static_cast<float>(-local.tm_gmtoff); // UTC = local + utcOffset
    }
    if (const passwd* user = getpwuid(geteuid()); user && user->pw_name)
        a.owner = user->pw_name;
    else if (const char* name = std::getenv("USER"); name && *name)
        a.owner = name;
    return a;
}

// The shapes the commit stage builds (--stats "geometry").
GeometryCounts geometry_counts(const SceneDesc& scene) {
    GeometryCounts c;
    c.shapes = scene.shapes.size();
    c.definitions = scene.definitions.size();
    for (const ShapeDesc& s : scene.shapes) {
        c.meshes += s.kind == ShapeKind::mesh;
        c.instances += s.kind == ShapeKind::instance;
    }
    for (const DefinitionDesc& d : scene.definitions)
        for (const ShapeDesc& s : d.shapes) c.meshes += s.kind == ShapeKind::mesh;
    return c;
}

// A frame in which no camera ray hit anything (coverage 0 in every pixel of the rendered
// window, docs/aovs.md "A") is almost always a camera pointing away from the scene: say so.
void warn_if_all_background(const Film& film, const Region& window, int frame, StderrLogger& log) {
    if (film.alpha.empty() || window.empty()) return;
    for (int y = window.y0; y < window.y1; ++y)
        for (int x = window.x0; x < window.x1; ++x)
            if (film.alpha[film.index(x, y)] != 0.0f) return;
    log.warn("frame " + std::to_string(frame) +
             ": every pixel is background (no camera ray hit a shape; check the camera)");
}

} // namespace

int run_render(const Options& o, StderrLogger& log, SignalState& signals,
               std::optional<ProgressReporter>& progress) {
    const auto load_start = std::chrono::steady_clock::now();
    // The limits and their watchdog come first: load, check and the Embree build honour them too.
    // The watchdog turns a limit into a clean stop (exit 5) before the scheduler's own kill.
    const LimitWatchdog limits(o, signals, load_start);
    const long long memory_limit = limits.memory_limit();
    // Polled by the loader, the SDL reader, validation, the build and the renderer.
    const StopToken stop(signals.cancel, signals.limit, memory_limit);
    // Outputs written so far (earlier frames): what a stop reports instead of "no output".
    std::vector<std::string> written;
    auto what_was_written = [&](int frame) {
        if (written.empty()) return std::string("no output written");
        std::string list;
        for (const std::string& w : written) list += (list.empty() ? "" : ", ") + w;
        return "frame " + std::to_string(frame) + " not written; written before: " + list;
    };
    int current_frame = o.frame.value_or(0);
    auto limit_error = [&]() { return limits.limit_error(what_was_written(current_frame)); };
    // A stage that stopped (load, validation, build: they throw k_stop_message) gets the CLI's
    // message: the limit's, or the signal's. Before any pixel of the frame exists, SIGUSR1 has
    // nothing to checkpoint, and says so (exit 75: a rerun starts the frame again).
    auto staged = [&](auto&& stage) {
        try {
            return stage();
        } catch (const Error& e) {
            if (!is_stop(e)) throw;
            if (signals.limit.load() != 0) throw limit_error();
            const int sig = signals.signal.load();
            if (sig == SIGUSR1)
                throw Error(ErrorKind::interrupted, "interrupted by SIGUSR1 before frame " +
                                                        std::to_string(current_frame) +
                                                        " was rendered: no checkpoint written; " +
                                                        what_was_written(current_frame));
            throw Error(ErrorKind::interrupted, "interrupted by signal " + std::to_string(sig) +
                                                    "; " + what_was_written(current_frame));
        }
    };
    PluginRegistry registry(default_plugin_dirs());
    // The frames (--frames LIST or --frame N) come before the scene, which is read at the first
    // of them: frame 0 may not exist in an animation (POV-Ray's portfolio scenes index an array
    // by frame_number - 1, and fail at frame 0 in POV-Ray too). One read also tells whether
    // anything is keyed by the frame, so later frames are read again only then.
    std::vector<int> frames = o.frames.empty() ? std::vector<int>{} : parse_frames(o.frames);
    if (o.frame) frames = {*o.frame};
    const bool numbered = !frames.empty();
    if (!numbered) frames = {0};
    bool animated = false;
    SceneDesc scene = staged([&] {
        return load_scene(o.scene, o.overrides, registry, frames.front(),
                          numbered ? &animated : nullptr, &log, o.preset, o.pov, &stop);
    });
    const double load_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
    const std::vector<std::string> loaded = registry.loaded_files();
    std::string plugins;
    for (const std::string& file : loaded)
        plugins += (plugins.empty() ? "" : ", ") + std::filesystem::path(file).stem().string();
    log.info("plugins loaded: " + (plugins.empty() ? std::string("none") : plugins));
    if (o.command == Command::check) {
        // What render would refuse of an image texture before decoding it (README "What `glint
        // check` checks"): its file, its header and the pixel limit.
        staged([&] { check_image_textures(scene, &stop); });
        log.info(o.scene + ": ok (" + std::to_string(scene.shapes.size()) + " shapes, " +
                 std::to_string(scene.lights.size()) + " lights)");
        return k_exit_ok;
    }
    apply_image_overrides(scene.image, ImageOverrides{o.width, o.height, o.spp},
                          "options --width/--height");
    for (const std::string& name : o.aovs)
        for (Aov a : aov_list(name))
            if (std::find(scene.image.aovs.begin(), scene.image.aovs.end(), a) ==
                scene.image.aovs.end())
                scene.image.aovs.push_back(a);

    if (o.pixel) {
        const auto [px, py] = *o.pixel;
        if (px >= scene.image.width || py >= scene.image.height)
            throw Error(ErrorKind::scene, "option --pixel: " + std::to_string(px) + "," +
                                              std::to_string(py) + " is outside the " +
                                              std::to_string(scene.image.width) + "x" +
                                              std::to_string(scene.image.height) + " image");
        AccelOptions accel = accel_options_for(scene.quality);
        accel.stop = &stop;
        RenderStats stats;
        Color c;
        // Clang 14 cannot capture structured bindings (C++20 P1091, not in it yet): copies.
        const int x = px, y = py;
        staged([&] {
            auto render_scene = build_render_scene(scene, registry, accel, find_ocio_config(o));
            c = render_pixel(*render_scene, x, y, o.seed.value_or(0), stats, stop.flag());
            stop.check(); // a stopped pixel is partial: never printed
            return 0;
        });
        Film one(1, 1); // the value an output would hold
        one.set_pixel(0, 0, c);
        decode_working_space(one, scene.image);
        c = one.pixel(0, 0);
        if (stats.nonfinite_samples > 0) {
            if (o.fail_on_nan)
                throw Error(ErrorKind::render, nonfinite_report(stats) + "; --fail-on-nan");
            log.warn(nonfinite_report(stats));
        }
        std::printf("pixel %d,%d: %.9g %.9g %.9g (%llu camera, %llu shadow, %llu secondary rays)\n",
                    px, py, static_cast<double>(c[0]), static_cast<double>(c[1]),
                    static_cast<double>(c[2]), static_cast<unsigned long long>(stats.rays.camera),
                    static_cast<unsigned long long>(stats.rays.shadow),
                    static_cast<unsigned long long>(stats.rays.secondary));
        return k_exit_ok;
    }

    std::vector<std::string> outputs = o.outputs;
    if (outputs.empty()) outputs.push_back(default_output(o.scene));
    OutputSettings settings;
    settings.half_float = o.half;
    settings.compression = o.compression;
    settings.alpha = o.alpha;
    settings.aov_files = o.aov_files;
    settings.color = ColorSettings{find_ocio_config(o), o.display, o.view, o.exposure, o.look};
    settings.attributes = cryptomatte_metadata(scene);
    bool needs_ocio = false;
    for (const std::string& out : outputs) needs_ocio |= output_kind(out) == OutputKind::display;
    if (needs_ocio && !std::filesystem::exists(settings.color.ocio_config))
        throw Error(ErrorKind::missing_file,
                    "OCIO config \"" + settings.color.ocio_config + "\": does not exist");

    // Several frames need a frame token in every output.
    if (frames.size() > 1)
        for (const std::string& out : outputs)
            if (!has_frame_token(out))
                throw Error(ErrorKind::scene, "output \"" + out +
                                                  "\": " + std::to_string(frames.size()) +
                                                  " frames but no frame token (use #### or %04d)");
    if (frames.size() > 1 && !o.stats.empty() && !has_frame_token(o.stats))
        throw Error(ErrorKind::scene, "option --stats \"" + o.stats +
                                          "\": " + std::to_string(frames.size()) +
                                          " frames but no frame token (use #### or %04d)");
    refuse_outputs_naming_inputs(scene.input_files, outputs, o.stats, frames, numbered);
    require_output_folders(outputs, o.stats, frames, numbered);

    // Region: --region, or a tile of a grid (--tile K/N: N horizontal bands; --tiles CxR --tile K).
    const int width = scene.image.width, height = scene.image.height;
    Region region;
    if (!o.region.empty()) region = parse_region(o.region);
    if (!o.tile.empty()) region = parse_tile(o.tile, o.tiles, width, height);
    if (!region.empty() && (region.x1 > width || region.y1 > height))
        throw Error(ErrorKind::scene, "option --region: outside the " + std::to_string(width) +
                                          "x" + std::to_string(height) + " image");
    progress.emplace(parse_progress(o.progress, o.quiet, ::isatty(STDERR_FILENO) != 0),
                     numbered ? frames : std::vector<int>{});
    const int threads = thread_budget(o.threads);
    current_frame = frames.front();

    auto seconds_since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    auto build_start = std::chrono::steady_clock::now();
    AccelOptions accel_options = accel_options_for(scene.quality);
    accel_options.stop = &stop;
    accel_options.texture_cache_bytes =
        o.texture_cache_size.empty()
            ? -1
            : parse_bytes(o.texture_cache_size, "--texture-cache-size", true);
    auto render_scene = staged([&] {
        return build_render_scene(scene, registry, accel_options, settings.color.ocio_config);
    });
    double build_seconds = seconds_since(build_start); // plugins, textures, Embree BVH
    for (const std::string& warning : render_scene->warnings) log.warn(warning);

    // --stats: the first frame's stages and total start with the command (load_start).
    auto frame_origin = load_start;
    double frame_load_s = load_seconds, frame_build_s = build_seconds;
    const std::string scene_sha256 = content_sha256(scene.input_files);
    CameraDesc frame_camera = scene.camera; // the frame's, for the EXR's standard attributes
    for (std::size_t frame_index = 0; frame_index < frames.size(); ++frame_index) {
        const int frame = frames[frame_index];
        current_frame = frame;
        if (signals.cancel.load()) {
            // A signal or a limit arrived while the previous frame's outputs were written: they
            // were finished; stop before this frame.
            if (signals.limit.load() != 0) throw limit_error();
            throw Error(ErrorKind::interrupted, "interrupted by signal " +
                                                    std::to_string(signals.signal.load()) + "; " +
                                                    what_was_written(frame));
        }
        if (animated && frame_index > 0) {
            // Keyed values change per frame: evaluate, validate and commit this frame's scene
            // (the first frame's is the one read above).
            const auto frame_load_start = std::chrono::steady_clock::now();
            SceneDesc frame_scene = staged([&] {
                return load_scene(o.scene, o.overrides, registry, frame, nullptr, &log, o.preset,
                                  o.pov, &stop);
            });
            frame_load_s = seconds_since(frame_load_start);
            frame_scene.image = scene.image;
            frame_camera = frame_scene.camera;
            build_start = std::chrono::steady_clock::now();
            AccelOptions frame_options = accel_options_for(frame_scene.quality);
            frame_options.stop = &stop;
            frame_options.texture_cache_bytes = accel_options.texture_cache_bytes;
            render_scene = staged([&] {
                return build_render_scene(frame_scene, registry, frame_options,
                                          settings.color.ocio_config);
            });
            build_seconds = seconds_since(build_start);
            frame_build_s = build_seconds;
        }
        std::vector<std::string> outs;
        for (const std::string& out : outputs)
            outs.push_back(numbered ? expand_frame(out, frame) : out);
        RenderOptions ro;
        ro.threads = threads;
        ro.seed = o.seed.value_or(0);
        ro.region = region;
        ro.cancel = &signals.cancel;
        const auto complete = [&](const std::string& out) {
            return is_complete_output(out, width, height, effective_region(*render_scene, ro));
        };
        if (o.skip_existing && std::all_of(outs.begin(), outs.end(), complete)) {
            log.info("frame " + std::to_string(frame) + ": complete outputs exist, skipped");
            progress->skip_frame(frame_index);
            continue;
        }
        // Everything that decides the pixels; tiles of one frame must agree on it to be merged.
        // The scene is named by its content (its file, includes, glTF files and textures), not
        // by the path as typed: ../s.yaml, /abs/s.yaml and a symlink to it are one scene.
        std::string frame_settings = "scene sha256:" + scene_sha256 + " frame " +
                                     std::to_string(frame) + " " + std::to_string(width) + "x" +
                                     std::to_string(height) + " spp " +
                                     std::to_string(scene.image.samples_per_pixel) + " seed " +
                                     std::to_string(o.seed.value_or(0));
        for (const std::string& ov : o.overrides) frame_settings += " --set " + ov;
        if (!scene.image.aovs.empty()) {
            frame_settings += " aovs";
            for (Aov a : scene.image.aovs) frame_settings += std::string(" ") + aov_name(a);
        }
        if (!o.preset.empty()) frame_settings += " --preset " + o.preset;

        const Region window = effective_region(*render_scene, ro);
        const std::string checkpoint = outs.front() + ".checkpoint.exr";
        std::vector<char> tiles_done;
        Film resume_film;
        if (o.resume && std::filesystem::exists(checkpoint)) {
            std::string problem;
            switch (read_checkpoint(checkpoint, frame_settings, width, height, window, resume_film,
                                    tiles_done, problem)) {
            case CheckpointStatus::usable:
                ro.tiles_done = &tiles_done;
                ro.resume_film = &resume_film;
                log.info("resuming from " + checkpoint);
                break;
            case CheckpointStatus::other_settings:
                log.warn(checkpoint + ": from other render settings; rendering from scratch");
                break;
            case CheckpointStatus::corrupt: {
                // Moved aside, not fatal: a retry loop (--resume) must be able to finish the
                // frame, and the file stays for a post-mortem.
                const std::string aside = checkpoint + ".corrupt";
                std::error_code ec;
                std::filesystem::rename(checkpoint, aside, ec);
                if (ec) std::filesystem::remove(checkpoint, ec);
                log.warn(checkpoint + ": corrupt (" + problem + "); " +
                         (ec ? std::string("removed") : "moved to " + aside) +
                         ", rendering from scratch");
                tiles_done.clear();
                break;
            }
            }
        }
        if (!ro.tiles_done) ro.tiles_done = &tiles_done;
        progress->begin_frame(frame_index);
        ro.progress = [&progress](int done, int total) { progress->update(done, total); };
        log.info("rendering " + o.scene + (numbered ? " frame " + std::to_string(frame) : "") +
                 " at " + std::to_string(width) + "x" + std::to_string(height) + ", " +
                 std::to_string(scene.image.samples_per_pixel) + " spp, " +
                 std::to_string(threads) + " threads");
        RenderResult result;
        try {
            Film partial;
            try {
                result = render(*render_scene, ro, &partial);
            } catch (const Error& e) {
                if (e.kind() != ErrorKind::interrupted) throw;
                if (signals.signal.load() == SIGUSR1) {
                    // The renderer stops only with a tile left undone, so this is never the
                    // checkpoint of a finished frame.
                    write_checkpoint(checkpoint, partial, frame_settings, window, tiles_done);
                    throw Error(ErrorKind::interrupted,
                                "interrupted by SIGUSR1: checkpoint " + checkpoint +
                                    " written; rerun with --resume to continue" +
                                    (written.empty() ? "" : " (" + what_was_written(frame) + ")"));
                }
                throw;
            }
        } catch (const Error& e) {
            if (e.kind() == ErrorKind::interrupted && signals.limit.load() != 0)
                throw limit_error();
            if (e.kind() == ErrorKind::interrupted && signals.signal.load() != SIGUSR1)
                throw Error(ErrorKind::interrupted, "interrupted by signal " +
                                                        std::to_string(signals.signal.load()) +
                                                        "; " + what_was_written(frame));
            throw;
        }
        progress->end_frame();
        if (signals.limit.load() != 0) throw limit_error(); // reached just as the render ended
        const RenderStats& st = result.stats;
        const std::uint64_t rays = st.rays.camera + st.rays.shadow + st.rays.secondary;
        std::ostringstream summary;
        summary.precision(3);
        summary << "rendered in " << st.seconds << " s: " << format_count(st.rays.camera)
                << " camera, " << format_count(st.rays.shadow) << " shadow, "
                << format_count(st.rays.secondary) << " secondary rays ("
                << (st.seconds > 0 ? static_cast<double>(rays) / st.seconds / 1e6 : 0.0)
                << " Mrays/s)";
        log.info(summary.str());
        warn_if_all_background(result.film, window, frame, log);
        std::optional<BareEmbreeStats> bare;
        if (o.bare_embree) {
            // Recording every query slows the render that records it (one growing vector of
            // rays per tile), so the rate compared is the plain render's above. A second
            // render, same seed and pixels, records the same ray tree (its counters are
            // checked against the plain one's); then the same queries again, shading and hit
            // records left out: the intersection ceiling this render's ray tree allows.
            RenderOptions recording_options = ro;
            std::vector<char> recording_tiles;
            recording_options.tiles_done = &recording_tiles;
            recording_options.resume_film = nullptr;
            recording_options.progress = nullptr;
            recording_options.record_queries = true;
            const RenderStats recording = render(*render_scene, recording_options).stats;
            const RayCounters& a = st.rays;
            const RayCounters& b = recording.rays;
            bare = BareEmbreeStats{};
            bare->same_rays = a.camera == b.camera && a.shadow == b.shadow &&
                              a.secondary == b.secondary && a.invalid == b.invalid;
            bare->recording_render_s = recording.seconds;
            bare->queries = b.recorded.size();
            bare->seconds = render_scene->accel->replay(b.recorded, threads);
            const double n = static_cast<double>(bare->queries);
            std::ostringstream line;
            line.precision(3);
            line << "bare Embree: the same " << format_count(bare->queries) << " queries in "
                 << bare->seconds << " s (" << n / bare->seconds / 1e6
                 << " Mrays/s); the plain render reaches " << (n / st.seconds) / (n / bare->seconds)
                 << " of that rate (the recording render took " << recording.seconds << " s)";
            log.info(line.str());
            if (!bare->same_rays)
                log.warn("--bare-embree: the recording render's ray counts differ from the "
                         "plain render's (a resumed frame?); the rate ratio compares different "
                         "queries");
        }
        if (st.rays.invalid > 0)
            log.warn(format_count(st.rays.invalid) +
                     " rays with non-finite or degenerate values were rejected before Embree");
        if (st.nonfinite_samples > 0) {
            // The renderer kept them out of the image; with --fail-on-nan nothing is written.
            const std::string what = nonfinite_report(st);
            if (o.fail_on_nan)
                throw Error(ErrorKind::render,
                            what +
                                "; --fail-on-nan: no output written (reproduce one with "
                                "--pixel " +
                                std::to_string(st.first_nonfinite_x) + "," +
                                std::to_string(st.first_nonfinite_y) + ")");
            log.warn(what);
        }

        settings.window = window;
        settings.threads = threads;
        settings.standard = standard_attributes(frame_camera, scene.fps, width, height);
        settings.metadata = {{"scene", o.scene},
                             {"plugins", plugins},
                             {"spp", std::to_string(scene.image.samples_per_pixel)},
                             {"seed", std::to_string(ro.seed)},
                             {"frame", std::to_string(frame)},
                             {"fps", std::to_string(scene.fps)},
                             {"frame_settings", frame_settings},
                             {"scene_sha256", scene_sha256},
                             {"integrator", scene.integrator.type}};
        const auto write_start = std::chrono::steady_clock::now();
        decode_working_space(result.film, scene.image);
        // The frame is finished: a signal from here on no longer throws it away. Every output
        // of the frame is written in full, then the loop stops before the next frame, so the
        // outputs on disk are always a frame's whole set.
        for (const std::string& out : outs) {
            write_image(result.film, out, settings);
            written.push_back(out);
            log.info("wrote " + out);
        }
        if (signals.cancel.load() && signals.limit.load() == 0)
            log.info("signal " + std::to_string(signals.signal.load()) + " arrived after frame " +
                     std::to_string(frame) + " was rendered: its outputs were written first");
        std::error_code ignored;
        std::filesystem::remove(checkpoint, ignored);
        if (!o.stats.empty()) {
            const double write_s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start)
                    .count();
            // The whole wall time of the frame (issue 14): from the command's start for the
            // first frame, from the previous frame's end after it; load and build count only
            // where this frame did them.
            const double total_s = seconds_since(frame_origin);
            const GeometryCounts geometry = geometry_counts(scene);
            write_stats(numbered ? expand_frame(o.stats, frame) : o.stats, frame, threads, window,
                        scene.image.samples_per_pixel, ro.seed, frame_load_s, frame_build_s, st,
                        write_s, total_s, outs, bare ? &*bare : nullptr, &geometry);
        }
        frame_origin = std::chrono::steady_clock::now();
        frame_load_s = 0.0;
        frame_build_s = 0.0;
    }
    return k_exit_ok;
}

} // namespace glint::cli
