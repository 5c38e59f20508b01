// Farm polish through the real binary (issue 16, deliverables 4 and 6): progress over all the
// frames of a process, the OpenJD status and fail lines, --progress auto on a pipe and a
// terminal, glint merge by scene content, OpenEXR's standard attributes, and glint diff --json
// for identical images.
#include "glint/core/sha256.h"
#include "glint/image/compare.h"

#include "run_glint.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <pwd.h>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

struct CliRun {
    int code = -1;
    std::string out; // stdout (stderr too when `merge_stderr`)
};

CliRun run(const std::string& args, bool merge_stderr = false, const std::string& cd = "") {
    const fs::path err = test::unread_stderr_file();
    const std::string cmd = (cd.empty() ? "" : "cd " + cd + " && ") + std::string(GLINT_BINARY) +
                            " " + args + (merge_stderr ? " 2>&1" : " 2>'" + err.string() + "'");
    CliRun r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe)) r.out += buf;
    const int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (!merge_stderr) test::show_sanitizer_report(args, err);
    return r;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// 32×24 pixels, one sample: every render here takes milliseconds.
const std::string k_tiny = "glint: 1\n"
                           "image: {resolution: [32, 24], spp: 1}\n"
                           "animation: {fps: 25}\n"
                           "camera: {position: [0, 0, 5], look_at: [0, 0, 0], fov: 40}\n"
                           "materials: {m: {type: hall, color: [0.8, 0.3, 0.2]}}\n"
                           "shapes: [{type: sphere, center: [0, 0, 0], radius: 1, material: m}]\n"
                           "lights: [{type: point, position: [3, 3, 4], intensity: 1}]\n";

fs::path write_scene(const fs::path& dir, const std::string& name, const std::string& text) {
    const fs::path path = dir / name;
    std::ofstream(path) << text;
    return path;
}

} // namespace

TEST(FarmPolish, ProgressRisesOnceOverAllFramesOfAProcess) {
    const fs::path dir = test::scratch_dir("glint_polish_", "progress");
    const std::string scene = write_scene(dir, "s.yaml", k_tiny).string();
    const CliRun alf =
        run("render " + scene + " --frames 1-4 --progress alf -o " + (dir / "a.#.exr").string());
    ASSERT_EQ(alf.code, 0);
    std::vector<int> pct;
    const std::regex line("ALF_PROGRESS ([0-9]+)%");
    for (const std::string& l : lines_of(alf.out)) {
        std::smatch m;
        ASSERT_TRUE(std::regex_match(l, m, line)) << l;
        pct.push_back(std::stoi(m[1]));
    }
    // Strictly rising, through each frame's end (25, 50, 75 %), to 100 % exactly once.
    ASSERT_FALSE(pct.empty());
    for (std::size_t i = 1; i < pct.size(); ++i) EXPECT_GT(pct[i], pct[i - 1]) << alf.out;
    for (int end : {25, 50, 75, 100})
        EXPECT_NE(std::find(pct.begin(), pct.end(), end), pct.end()) << end << "\n" << alf.out;
    EXPECT_EQ(pct.back(), 100);

    // JSON: the process's pct and eta_s, and the current frame with its own frame_pct.
    const CliRun json =
        run("render " + scene + " --frames 7-8 --progress json -o " + (dir / "j.#.exr").string());
    ASSERT_EQ(json.code, 0);
    const std::regex object(R"(\{"frame": (7|8), "frame_index": ([01]), "frames": 2, )"
                            R"("frame_pct": ([0-9.]+), "pct": ([0-9.]+), "eta_s": [0-9.]+\})");
    double last = -1.0;
    for (const std::string& l : lines_of(json.out)) {
        std::smatch m;
        ASSERT_TRUE(std::regex_match(l, m, object)) << l;
        const double frame_pct = std::stod(m[3]), total = std::stod(m[4]);
        // Both printed to 0.1: within rounding of each other.
        EXPECT_NEAR(total, m[2] == "0" ? frame_pct / 2 : 50.0 + frame_pct / 2, 0.051) << l;
        EXPECT_GT(total, last);
        last = total;
    }
    EXPECT_EQ(lines_of(json.out).back().substr(0, 64),
              R"({"frame": 8, "frame_index": 1, "frames": 2, "frame_pct": 100.0, )");
    fs::remove_all(dir);
}

TEST(FarmPolish, OpenJdStatusAndFailLines) {
    const fs::path dir = test::scratch_dir("glint_polish_", "openjd");
    const std::string scene = write_scene(dir, "s.yaml", k_tiny).string();
    const CliRun ok =
        run("render " + scene + " --frames 3-4 --progress openjd -o " + (dir / "o.#.exr").string());
    ASSERT_EQ(ok.code, 0);
    const std::vector<std::string> lines = lines_of(ok.out);
    ASSERT_GE(lines.size(), 4u);
    EXPECT_EQ(lines.front(), "openjd_status: rendering frame 3 (1 of 2)");
    const auto second = std::find(lines.begin(), lines.end(),
                                  std::string("openjd_status: rendering frame 4 (2 of 2)"));
    ASSERT_NE(second, lines.end()) << ok.out;
    EXPECT_EQ(*(second - 1), "openjd_progress: 50.0"); // frame 3 done: half of the process
    EXPECT_EQ(lines.back(), "openjd_progress: 100.0");
    for (const std::string& l : lines)
        EXPECT_TRUE(l.rfind("openjd_status: ", 0) == 0 || l.rfind("openjd_progress: ", 0) == 0)
            << l;

    // Skipped frames say so and count as done.
    const CliRun skip = run("render " + scene + " --frames 3-4 --skip-existing --progress " +
                            "openjd -o " + (dir / "o.#.exr").string());
    ASSERT_EQ(skip.code, 0);
    EXPECT_EQ(lines_of(skip.out),
              (std::vector<std::string>{
                  "openjd_status: frame 3 skipped, its outputs are complete (1 of 2)",
                  "openjd_progress: 50.0",
                  "openjd_status: frame 4 skipped, its outputs are complete (2 of 2)",
                  "openjd_progress: 100.0"}));

    // Failures: the first error line, on stdout where the runtime reads it; the exit code is
    // unchanged. Also for an error found before --progress itself is parsed.
    const CliRun bad = run("render " + scene + " --progress openjd --spp zero");
    EXPECT_EQ(bad.code, 2);
    EXPECT_EQ(
        bad.out,
        "openjd_fail: error: option --spp: expected an integer in [1, 65536], got \"zero\"\n");
    const std::string missing = (dir / "missing.yaml").string();
    const CliRun gone = run("render " + missing + " --progress openjd");
    EXPECT_EQ(gone.code, 3);
    EXPECT_EQ(gone.out, "openjd_fail: " + missing + ": error: scene file \"" + missing +
                            "\": does not exist\n");
    fs::remove_all(dir);
}

TEST(FarmPolish, AutoProgressIsABarOnATerminalAndNothingOnAPipe) {
    const fs::path dir = test::scratch_dir("glint_polish_", "auto");
    const std::string scene = write_scene(dir, "s.yaml", k_tiny).string();
    const std::string out = " -o " + (dir / "a.exr").string();
    // stdout a pipe, stderr not a terminal: no progress at all, by default or asked for auto.
    EXPECT_EQ(run("render " + scene + out).out, "");
    EXPECT_EQ(run("render " + scene + " --progress auto" + out).out, "");
    // On a terminal (script(1) gives the process a pseudo-terminal): the bar, ending at 100 %;
    // with -q nothing at all.
    auto on_terminal = [&](const std::string& args) {
        const std::string cmd = "script -qec '" + std::string(GLINT_BINARY) + " render " + scene +
                                args + out + "' /dev/null";
        std::string text;
        FILE* pipe = popen(cmd.c_str(), "r");
        char buf[4096];
        while (pipe && std::fgets(buf, sizeof buf, pipe)) text += buf;
        if (pipe) pclose(pipe);
        return text;
    };
    EXPECT_NE(on_terminal("").find("[####################] 100%"), std::string::npos);
    EXPECT_EQ(on_terminal(" -q"), "");
    fs::remove_all(dir);
}

TEST(FarmPolish, MergeComparesTheSceneByContentNotByPath) {
    const fs::path dir = test::scratch_dir("glint_polish_", "merge");
    fs::create_directories(dir / "shots");
    fs::create_directories(dir / "elsewhere");
    const fs::path scene = write_scene(dir / "shots", "s.yaml", k_tiny);
    fs::create_symlink(scene, dir / "link.yaml");
    const std::string common = " --progress none --tile ";
    // One band each: relative from another folder, absolute, and through a symlink.
    ASSERT_EQ(run("render ../shots/s.yaml" + common + "0/3 -o " + (dir / "t0.exr").string(), false,
                  (dir / "elsewhere").string())
                  .code,
              0);
    ASSERT_EQ(run("render " + scene.string() + common + "1/3 -o " + (dir / "t1.exr").string()).code,
              0);
    ASSERT_EQ(run("render " + (dir / "link.yaml").string() + common + "2/3 -o " +
                  (dir / "t2.exr").string())
                  .code,
              0);
    const std::string tiles =
        " " + (dir / "t0.exr").string() + " " + (dir / "t1.exr").string() + " ";
    ASSERT_EQ(run("merge -o " + (dir / "m.exr").string() + tiles + (dir / "t2.exr").string()).code,
              0);
    ASSERT_EQ(
        run("render " + scene.string() + " --progress none -o " + (dir / "w.exr").string()).code,
        0);
    const Film merged = read_linear_image((dir / "m.exr").string(), GLINT_OCIO_CONFIG);
    const Film whole = read_linear_image((dir / "w.exr").string(), GLINT_OCIO_CONFIG);
    EXPECT_EQ(merged.rgb, whole.rgb);

    // The identity is the SHA-256 over the SHA-256 of each input file (here the scene alone).
    Sha256 file;
    file.update(k_tiny);
    Sha256 all;
    all.update(file.hex() + "\n");
    Imf::InputFile t0((dir / "t0.exr").c_str());
    const auto* id = t0.header().findTypedAttribute<Imf::StringAttribute>("glint:scene_sha256");
    ASSERT_NE(id, nullptr);
    EXPECT_EQ(id->value(), all.hex());

    // A scene of other content under the same path is another scene: refused.
    std::string changed = k_tiny;
    changed.replace(changed.find("0.8, 0.3"), 8, "0.8, 0.4");
    write_scene(dir / "shots", "s.yaml", changed);
    ASSERT_EQ(run("render " + scene.string() + common + "2/3 -o " + (dir / "c2.exr").string()).code,
              0);
    const CliRun refused =
        run("merge -o " + (dir / "r.exr").string() + tiles + (dir / "c2.exr").string(), true);
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.out.find("\": rendered with other settings"), std::string::npos)
        << refused.out;
    EXPECT_FALSE(fs::exists(dir / "r.exr"));
    fs::remove_all(dir);
}

TEST(FarmPolish, ExrCarriesOpenExrStandardAttributes) {
    const fs::path dir = test::scratch_dir("glint_polish_", "attributes");
    const std::string scene = write_scene(dir, "s.yaml", k_tiny).string();
    const fs::path out = dir / "a.exr";
    const std::time_t before = std::time(nullptr);
    ASSERT_EQ(run("render " + scene + " --progress none -o " + out.string()).code, 0);
    Imf::InputFile in(out.c_str());
    const Imf::Header& h = in.header();

    ASSERT_TRUE(Imf::hasFramesPerSecond(h));
    EXPECT_EQ(Imf::framesPerSecond(h).n, 25);
    EXPECT_EQ(Imf::framesPerSecond(h).d, 1u);

    // Camera at (0, 0, 5) looking at the origin: camera space is x right, y up, z along the
    // view, so the world point (1, 2, 0) is 5 in front, 1 right and 2 up.
    ASSERT_TRUE(Imf::hasWorldToCamera(h));
    Imath::V3f c;
    Imf::worldToCamera(h).multVecMatrix(Imath::V3f(1, 2, 0), c);
    EXPECT_NEAR(c.x, 1.0f, 1e-6f);
    EXPECT_NEAR(c.y, 2.0f, 1e-6f);
    EXPECT_NEAR(c.z, 5.0f, 1e-6f);

    // NDC: u = 1/2 + x / (2 z aspect tan(fov/2)), v = 1/2 − y / (2 z tan(fov/2)) with aspect
    // 32/24 and fov 40°; the point on the ray through the top-left corner is (0, 0).
    ASSERT_TRUE(Imf::hasWorldToNDC(h));
    const Imath::M44f ndc = Imf::worldToNDC(h);
    const double t = std::tan(20.0 * M_PI / 180.0), aspect = 32.0 / 24.0;
    Imath::V3f n;
    ndc.multVecMatrix(Imath::V3f(1, 2, 0), n);
    EXPECT_NEAR(n.x, 0.5 + 1.0 / (2 * 5 * aspect * t), 1e-6);
    EXPECT_NEAR(n.y, 0.5 - 2.0 / (2 * 5 * t), 1e-6);
    ndc.multVecMatrix(
        Imath::V3f(static_cast<float>(-3 * aspect * t), static_cast<float>(3 * t), 2.0f), n);
    EXPECT_NEAR(n.x, 0.0f, 1e-6f);
    EXPECT_NEAR(n.y, 0.0f, 1e-6f);

    // capDate: the local time of the render, as ImfStandardAttributes.h formats it.
    ASSERT_TRUE(Imf::hasCapDate(h));
    EXPECT_TRUE(std::regex_match(Imf::capDate(h), std::regex(R"(\d{4}:\d\d:\d\d \d\d:\d\d:\d\d)")))
        << Imf::capDate(h);
    std::tm local{};
    localtime_r(&before, &local);
    char year[8];
    std::strftime(year, sizeof year, "%Y", &local);
    EXPECT_EQ(Imf::capDate(h).substr(0, 4), year);
    ASSERT_TRUE(Imf::hasUtcOffset(h));
    EXPECT_EQ(Imf::utcOffset(h), static_cast<float>(-local.tm_gmtoff));
    ASSERT_TRUE(Imf::hasOwner(h));
    EXPECT_EQ(Imf::owner(h), std::string(getpwuid(geteuid())->pw_name));
    // glint's own attributes are still there.
    EXPECT_NE(h.findTypedAttribute<Imf::StringAttribute>("glint:fps"), nullptr);
    fs::remove_all(dir);
}

TEST(FarmPolish, DiffJsonOfIdenticalImagesIsValidJson) {
    const fs::path dir = test::scratch_dir("glint_polish_", "diff");
    const std::string scene = write_scene(dir, "s.yaml", k_tiny).string();
    ASSERT_EQ(run("render " + scene + " --progress none -o " + (dir / "a.exr").string()).code, 0);
    const CliRun same =
        run("diff " + (dir / "a.exr").string() + " " + (dir / "a.exr").string() + " --json");
    EXPECT_EQ(same.code, 0);
    // Infinite PSNR (no difference at all) is null: JSON has no infinity (RFC 8259 §6).
    EXPECT_NE(same.out.find("\"rmse\": 0, \"psnr\": null, "), std::string::npos) << same.out;
    EXPECT_EQ(same.out.find("1e999"), std::string::npos);
    fs::remove_all(dir);
}

TEST(FarmPolish, NoPlaceholderPluginsRemain) {
    // The built-in placeholder material "diffuse" and integrator "direct" are gone: every
    // material and integrator is a plugin, and a scene naming them is an error.
    const CliRun plugins = run("plugins");
    EXPECT_EQ(plugins.code, 0);
    EXPECT_EQ(plugins.out.find("integrator direct"), std::string::npos);
    EXPECT_EQ(plugins.out.find("material diffuse"), std::string::npos);
    EXPECT_NE(plugins.out.find("integrator whitted"), std::string::npos);
    const fs::path dir = test::scratch_dir("glint_polish_", "placeholders");
    std::string text = k_tiny + "integrator: {type: direct}\n";
    const std::string scene = write_scene(dir, "s.yaml", text).string();
    EXPECT_EQ(run("check " + scene).code, 2);
    fs::remove_all(dir);
}
