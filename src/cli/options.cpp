#include "options.h"

#include "glint/core/error.h"
#include "glint/image/aov.h"

#include <charconv>
#include <cmath>

namespace glint::cli {

namespace {

int parse_int(const std::string& flag, const std::string& text, int min, int max) {
    int value = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || value < min || value > max)
        throw Error(ErrorKind::scene, "option " + flag + ": expected an integer in [" +
                                          std::to_string(min) + ", " + std::to_string(max) +
                                          "], got \"" + text + "\"");
    return value;
}

double parse_number(const std::string& flag, const std::string& text) {
    double value = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !(value >= 0.0) ||
        !std::isfinite(value))
        throw Error(ErrorKind::scene,
                    "option " + flag + ": expected a number >= 0, got \"" + text + "\"");
    return value;
}

// Exposure in stops, either sign; ±64 stops (a factor 2^64) is far beyond any use.
double parse_stops(const std::string& flag, const std::string& text) {
    double value = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !(std::abs(value) <= 64.0))
        throw Error(ErrorKind::scene,
                    "option " + flag + ": expected stops in [-64, 64], got \"" + text + "\"");
    return value;
}

} // namespace

const char* help_text() {
    return R"(glint — a Whitted/Hall ray tracer on Embree

Usage:
  glint render SCENE [options]    render a scene file (YAML or JSON)
  glint check SCENE [--set ...]   validate a scene without rendering
  glint plugins [NAME]            list the plugins and their parameters (--markdown: as
                                  docs/plugins.md; --schema: as JSON Schema $defs)
  glint presets                   print the quality presets (draft, production, reference)
                                  and the knob values each one sets
  glint diff A B [options]        compare two images (exit 0 within tolerance, 1 over,
                                  2 cannot compare)
  glint convert IN -o OUT         re-encode an image: read as scene-linear (like glint diff),
                                  write like glint render (EXR linear, PNG through OCIO)
  glint merge -o F.exr TILE...    reassemble tiles (EXR data windows) into a frame, checking
                                  that they are complete, disjoint and from one render
  glint maketx IN... [--colorspace CS] [-o FILE]
                                  convert image textures (scene-linear, MIP-mapped) into the
                                  texture cache ahead of the renders, or one into FILE
  glint export-pov SCENE -o F.pov the scene as POV-Ray 3.7 SDL; warns about terms POV-Ray
                                  cannot express (--strict: refuses, exit 2)
  glint import-pov SCENE.pov -o F.yaml
                                  the POV-Ray scene as glint YAML (includes, macros and loops
                                  flattened), to move a scene to glint for good
  glint --version                 print the version
  glint --help                    print this help

Output:
  -o, --output FILE     write FILE; repeatable. .exr is scene-linear; .png, .jpg, .tif are
                        display-referred through OpenColorIO. Default: SCENE's name + .exr
  --half                write EXR as half floats (default: 32-bit float); values beyond
                        65504, the largest finite half, are clamped to it
  --compression METHOD  EXR compression: none, rle, zips, zip, piz (lossless only); zip and
                        zips take a zlib level, zip:4 (1 fastest to 9 smallest; default zip:1;
                        POV-Ray 3.7's +FE writes zip at OpenEXR's default level 4)
  --no-alpha            write EXR without the coverage channel A (R, G, B only, as POV-Ray
                        writes without +UA)
  --ocio PATH           OpenColorIO config (default: $OCIO, else the config shipped with glint)
  --display NAME        OCIO display for PNG/JPEG/TIFF (default: the config's default)
  --view NAME           OCIO view (default: the display's default; shipped: Standard,
                        "ACES 1.0 - SDR Video", Raw)
  --aov NAME            also write this AOV as layers of the EXR (repeatable; added to the
                        scene's image.aovs): depth, position, normal, geometric_normal, albedo,
                        object_id, material_id, the Hall terms ambient, diffuse, highlight,
                        transmitted_highlight, mirror, refraction, emission, background;
                        crypto_object, crypto_material (cryptomatte); hall = the eight terms,
                        all = everything (docs/aovs.md)
  --aov-files           write each AOV to its own EXR, OUT.LAYER.exr (OUT.exr keeps R,G,B,A)
  --exposure STOPS      PNG/JPEG/TIFF: scene-linear values × 2^STOPS before the view (EXR
                        files keep the film unchanged); default 0
  --look NAME           PNG/JPEG/TIFF: apply the config's OCIO look NAME before the view

Scene overrides:
  --width W, --height H image resolution in pixels
  --spp N               samples per pixel
  --set KEY.PATH=VALUE  override any scene value (YAML syntax), e.g. --set camera.fov=30;
                        repeatable; a path that matches nothing is an error
  --camera NAME         use the camera NAME (or index N) of the scene's glTF files; an
                        unknown name lists them; --set camera.KEY=... still applies after it
  --preset NAME         quality preset (draft, production, reference; see glint presets):
                        fills the knobs the scene and --set leave unwritten

POV-Ray scenes (SCENE.pov is read directly; docs/povray-import.md):
  --lenient             render without the features glint cannot express yet, warning about
                        each (default: exit 2 listing every one)
  -L, --library-path DIR  search DIR for #include files after the scene's folder and before
                        POV-Ray's system include folder; repeatable (POV-Ray's +L)
  --initial-frame N, --final-frame N, --initial-clock C, --final-clock C
                        POV-Ray's +KFI/+KFF/+KI/+KF: frame F has clock = C0 + (F - N0)·(C1 -
                        C0)/(N1 - N0); defaults 0, 1, 0, 1 (clock = frame number)

Execution:
  --threads N           render threads (default 0 = all cores)
  --seed N              sampling seed (default 0)
  --pixel X,Y           render only pixel (X, Y) (column, row from the top) and print its
                        scene-linear value on stdout; writes no file
  --fail-on-nan         fail (exit 1, no output written) when any sample is NaN or
                        infinite; without it such samples are left out of their pixel,
                        counted and reported with the first pixel
  -q, --quiet           only warnings and errors on stderr
  --bare-embree         after rendering, render again recording every query, trace those
                        through Embree with no shading, and report the plain render's query
                        rate against that bare rate (the intersection ceiling)

Render farm:
  --frames LIST         frames to render, e.g. 1-100x2,150,200-210 (outputs need #### or %04d)
  --frame N             one frame
  --region X0,Y0,X1,Y1  render only these pixels (half-open, top-left origin); EXR keeps the
                        whole frame as display window and the region as data window
  --tile K/N            tile K (0-based) of N horizontal bands; or --tiles CxR --tile K
  --progress FORMAT     auto (a bar on stderr when it is a terminal, else nothing), tty, alf
                        (ALF_PROGRESS n%), openjd (openjd_progress: n.n, openjd_status: and
                        openjd_fail: lines), json (one object per line: frame, frame_pct,
                        pct, eta_s), none. On stdout, flushed; one 0-100 % run over all the
                        frames of the process. -q turns auto and tty off
  --stats FILE          per-frame JSON: version, seed, threads, region, times, rays, memory
  --skip-existing       skip frames whose outputs all read back complete (EXR: in full,
                        glint:complete, the frame's size; PNG/JPEG/TIFF: decode in full)
  --resume              continue a frame from its checkpoint (written on SIGUSR1, exit 75)
  --time-limit T        stop cleanly with exit 5 after T (90, 90s, 15m, 2h), before a
                        scheduler's own limit kills the job
  --max-memory M        stop cleanly with exit 5 when the peak memory exceeds M (512M, 2G),
                        or before an allocation (Embree's, a glTF import) would exceed it
                        (both limits: render, check, export-pov, import-pov, maketx)
  --texture-cache-size S  the texture cache's size limit (512M, 20G; 0: do not cache, convert
                        for this render only); least recently used entries are removed past
                        it. Default 10G, at most a tenth of the cache's file system
  Threads default to SLURM_CPUS_PER_TASK, else the CPU affinity mask. SIGTERM/SIGINT stop
  any stage (load, check, build) and the render within a sample, write nothing of that frame
  and exit 143/130; a frame already rendered is written in full first. The limits hold from
  the start of the process.

Image comparison (glint diff):
  --threshold T         a pixel differs when a channel differs by more than T (1e-3)
  --max-fraction F      pass when at most F of the pixels differ (0.005) ...
  --max-rmse R          ... and the RMSE is at most R (1e-3)
  --tolerances FILE     the three as YAML: {threshold: T, max_fraction: F, max_rmse: R}
  --heatmap OUT         write an image of the difference (log scale around T)
  --json                print the metrics as one JSON object

Exit codes: 0 ok, 1 render failure (also: non-finite samples with --fail-on-nan), 2 usage or
scene error, 3 missing input file, 4 cannot write output, 5 resource limit (--time-limit,
--max-memory, memory exhausted), 75 interrupted with a checkpoint (resumable), 128+n killed by
signal n.
)";
}

Options parse_options(int argc, char** argv) {
    Options o;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        o.command = Command::help;
        return o;
    }
    std::size_t i = 0;
    const std::string& first = args[0];
    if (first == "--help" || first == "-h" || first == "help") {
        o.command = Command::help;
        return o;
    }
    if (first == "--version") {
        o.command = Command::version;
        return o;
    }
    if (first == "render")
        o.command = Command::render;
    else if (first == "check")
        o.command = Command::check;
    else if (first == "plugins")
        o.command = Command::plugins;
    else if (first == "diff")
        o.command = Command::diff;
    else if (first == "export-pov")
        o.command = Command::export_pov;
    else if (first == "import-pov")
        o.command = Command::import_pov;
    else if (first == "convert")
        o.command = Command::convert;
    else if (first == "merge")
        o.command = Command::merge;
    else if (first == "presets")
        o.command = Command::presets;
    else if (first == "maketx")
        o.command = Command::maketx;
    else
        throw Error(ErrorKind::scene,
                    "unknown command \"" + first +
                        "\" (expected render, check, plugins, presets, diff, "
                        "export-pov, import-pov, convert, merge, maketx, --help or --version)");
    ++i;

    auto value = [&](const std::string& flag) -> std::string {
        if (i + 1 >= args.size())
            throw Error(ErrorKind::scene, "option " + flag + ": missing value");
        return args[++i];
    };
    for (; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "-o" || a == "--output")
            o.outputs.push_back(value(a));
        else if (a == "--set")
            o.overrides.push_back(value(a));
        else if (a == "--camera") {
            // First among the overrides, so `--set camera.KEY=...` edits the chosen camera
            // (src/scene/override.cpp reads the "--camera=" form).
            const std::string name = value(a);
            if (name.empty()) throw Error(ErrorKind::scene, "option --camera: empty name");
            std::erase_if(o.overrides,
                          [](const std::string& s) { return s.starts_with("--camera="); });
            o.overrides.insert(o.overrides.begin(), "--camera=" + name); // the last one given
        } else if (a == "--preset")
            o.preset = value(a);
        else if (a == "--bare-embree")
            o.bare_embree = true;
        else if (a == "--aov") {
            const std::string name = value(a);
            if (aov_list(name).empty())
                throw Error(ErrorKind::scene,
                            "option --aov: \"" + name +
                                "\" is not an AOV (expected one of: " + aov_names() + ")");
            o.aovs.push_back(name);
        } else if (a == "--aov-files")
            o.aov_files = true;
        else if (a == "--width")
            o.width = parse_int(a, value(a), 1, 65536);
        else if (a == "--height")
            o.height = parse_int(a, value(a), 1, 65536);
        else if (a == "--spp")
            o.spp = parse_int(a, value(a), 1, 65536);
        else if (a == "--threads")
            o.threads = parse_int(a, value(a), 0, 4096);
        else if (a == "--seed")
            o.seed = static_cast<unsigned>(parse_int(a, value(a), 0, 2147483647));
        else if (a == "--pixel") {
            const std::string v = value(a);
            const std::size_t comma = v.find(',');
            if (comma == std::string::npos)
                throw Error(ErrorKind::scene, "option --pixel: expected x,y, got \"" + v + "\"");
            o.pixel = std::make_pair(parse_int(a, v.substr(0, comma), 0, 65535),
                                     parse_int(a, v.substr(comma + 1), 0, 65535));
        } else if (a == "--ocio")
            o.ocio = value(a);
        else if (a == "--display")
            o.display = value(a);
        else if (a == "--view")
            o.view = value(a);
        else if (a == "--exposure")
            o.exposure = parse_stops(a, value(a));
        else if (a == "--look")
            o.look = value(a);
        else if (a == "--half")
            o.half = true;
        else if (a == "--compression") {
            const std::string v = value(a);
            const auto c = parse_exr_compression(v);
            if (!c)
                throw Error(ErrorKind::scene, "option --compression \"" + v +
                                                  "\": expected one of " + exr_compression_names());
            o.compression = *c;
        } else if (a == "--no-alpha")
            o.alpha = false;
        else if (a == "-q" || a == "--quiet")
            o.quiet = true;
        else if (a == "--markdown" && o.command == Command::plugins)
            o.markdown = true;
        else if (a == "--schema" && o.command == Command::plugins)
            o.schema = true;
        else if (o.command == Command::diff && a == "--threshold")
            o.threshold = parse_number(a, value(a));
        else if (o.command == Command::diff && a == "--max-fraction")
            o.max_fraction = parse_number(a, value(a));
        else if (o.command == Command::diff && a == "--max-rmse")
            o.max_rmse = parse_number(a, value(a));
        else if (o.command == Command::diff && a == "--tolerances")
            o.tolerances = value(a);
        else if (o.command == Command::diff && a == "--heatmap")
            o.heatmap = value(a);
        else if (o.command == Command::diff && a == "--json")
            o.json = true;
        else if (o.command == Command::export_pov && a == "--strict")
            o.strict = true;
        else if (a == "--lenient")
            o.pov.lenient = true;
        else if (a == "--library-path" || a == "-L")
            o.pov.library_paths.push_back(value(a));
        else if (a == "--initial-frame")
            o.pov.initial_frame = parse_int(a, value(a), -1000000000, 1000000000);
        else if (a == "--final-frame")
            o.pov.final_frame = parse_int(a, value(a), -1000000000, 1000000000);
        else if (a == "--initial-clock")
            o.pov.initial_clock = parse_number(a, value(a));
        else if (a == "--final-clock")
            o.pov.final_clock = parse_number(a, value(a));
        else if (a == "--frames")
            o.frames = value(a);
        else if (a == "--frame")
            o.frame = parse_int(a, value(a), -1000000000, 1000000000);
        else if (a == "--region")
            o.region = value(a);
        else if (a == "--tile")
            o.tile = value(a);
        else if (a == "--tiles")
            o.tiles = value(a);
        else if (a == "--progress")
            o.progress = value(a);
        else if (a == "--stats")
            o.stats = value(a);
        else if (a == "--fail-on-nan")
            o.fail_on_nan = true;
        else if (a == "--skip-existing")
            o.skip_existing = true;
        else if (a == "--resume")
            o.resume = true;
        else if (a == "--time-limit")
            o.time_limit = value(a);
        else if (a == "--max-memory")
            o.max_memory = value(a);
        else if (a == "--texture-cache-size")
            o.texture_cache_size = value(a);
        else if (o.command == Command::maketx && a == "--colorspace")
            o.colorspace = value(a);
        else if (a == "-h" || a == "--help")
            o.command = Command::help;
        else if (!a.empty() && a[0] == '-')
            throw Error(ErrorKind::scene, "unknown option \"" + a + "\" (see glint --help)");
        else if (o.command == Command::merge || o.command == Command::maketx)
            o.inputs.push_back(a);
        else if (o.scene.empty())
            o.scene = a;
        else if (o.command == Command::diff && o.second.empty())
            o.second = a;
        else
            throw Error(ErrorKind::scene, "unexpected argument \"" + a + "\" (one scene per run)");
    }
    if (o.width) o.pov.width = *o.width;
    if (o.height) o.pov.height = *o.height;
    if (o.command == Command::merge && (o.inputs.empty() || o.outputs.size() != 1))
        throw Error(ErrorKind::scene, "usage: glint merge -o FRAME.exr TILE.exr...");
    if (o.command != Command::help && o.command != Command::plugins &&
        o.command != Command::presets && o.command != Command::merge &&
        o.command != Command::maketx && o.scene.empty())
        throw Error(ErrorKind::scene, "missing SCENE (usage: glint render SCENE [options])");
    if (o.command == Command::diff && o.second.empty())
        throw Error(ErrorKind::scene, "missing image B (usage: glint diff A B [options])");
    if (o.command == Command::convert && o.outputs.empty())
        throw Error(ErrorKind::scene,
                    "glint convert needs -o OUT (usage: glint convert IN -o OUT)");
    if (o.command == Command::export_pov && o.outputs.size() != 1)
        throw Error(ErrorKind::scene, "glint export-pov needs exactly one -o FILE.pov");
    if (o.command == Command::check && !o.outputs.empty())
        throw Error(ErrorKind::scene, "option -o: not used by glint check");
    // The limits are honoured where a stop is polled (README "Farm"); elsewhere a limit that is
    // silently ignored would let a farm job run past it, so it is refused.
    const bool takes_limits = o.command == Command::render || o.command == Command::check ||
                              o.command == Command::export_pov ||
                              o.command == Command::import_pov || o.command == Command::maketx;
    if (!takes_limits && (!o.time_limit.empty() || !o.max_memory.empty()))
        throw Error(ErrorKind::scene,
                    std::string("option ") +
                        (o.time_limit.empty() ? "--max-memory" : "--time-limit") +
                        ": not used by this command (render, check, export-pov, import-pov and "
                        "maketx take it)");
    return o;
}

} // namespace glint::cli
