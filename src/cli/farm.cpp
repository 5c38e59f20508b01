#include "farm.h"
#include "stderr_logger.h"

#include "glint/core/error.h"

#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace glint::cli {

namespace {

int to_int(const std::string& s, const std::string& what) {
    int v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        throw Error(ErrorKind::scene, what + ": expected an integer, got \"" + s + "\"");
    return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t at = s.find(sep, start);
        out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return out;
        start = at + 1;
    }
}

double now_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

SignalState* g_signal_state = nullptr; // see install_signal_handlers

extern "C" void on_signal(int sig) {
    if (!g_signal_state) return;
    g_signal_state->signal.store(sig);
    g_signal_state->cancel.store(true);
}

} // namespace

std::vector<int> parse_frames(const std::string& spec) {
    const std::string what = "option --frames \"" + spec + "\"";
    std::vector<int> frames;
    std::set<int> seen;
    auto frame_number = [&what](const std::string& text) {
        const int f = to_int(text, what);
        if (f < -k_max_frame_number || f > k_max_frame_number)
            throw Error(ErrorKind::scene, what + ": frame " + text +
                                              " is out of range (expected frames within +-" +
                                              std::to_string(k_max_frame_number) + ")");
        return f;
    };
    for (const std::string& part : split(spec, ',')) {
        if (part.empty()) throw Error(ErrorKind::scene, what + ": empty item");
        std::string range = part;
        int step = 1;
        if (const std::size_t x = part.find('x'); x != std::string::npos) {
            range = part.substr(0, x);
            step = to_int(part.substr(x + 1), what);
            if (step < 1) throw Error(ErrorKind::scene, what + ": step must be at least 1");
        }
        int first = 0, last = 0;
        if (const std::size_t dash = range.find('-', 1); dash != std::string::npos) {
            first = frame_number(range.substr(0, dash));
            last = frame_number(range.substr(dash + 1));
        } else {
            first = last = frame_number(range);
        }
        if (last < first) throw Error(ErrorKind::scene, what + ": range ends before it starts");
        // In 64 bits: the frame numbers are bounded, so neither the count nor f + step overflows.
        const long long count = (static_cast<long long>(last) - first) / step + 1;
        if (count > static_cast<long long>(k_max_frames - frames.size()))
            throw Error(ErrorKind::scene, what + ": more than " + std::to_string(k_max_frames) +
                                              " frames (a limit, see the README's \"Limits\")");
        for (long long f = first; f <= last; f += step)
            if (seen.insert(static_cast<int>(f)).second) frames.push_back(static_cast<int>(f));
    }
    return frames;
}

bool has_frame_token(const std::string& path) {
    if (path.find('#') != std::string::npos) return true;
    for (std::size_t i = path.find('%'); i != std::string::npos; i = path.find('%', i + 1)) {
        std::size_t j = i + 1;
        while (j < path.size() && std::isdigit(static_cast<unsigned char>(path[j]))) ++j;
        if (j < path.size() && path[j] == 'd') return true;
    }
    return false;
}

std::string expand_frame(const std::string& path, int frame) {
    // A token's digits are formatted into 32 bytes; a wider one used to be cut silently, so that
    // every frame overwrote one file.
    constexpr std::size_t k_max_token_digits = 31;
    auto formatted = [&](std::size_t digits, const std::string& token) {
        if (digits > k_max_token_digits)
            throw Error(ErrorKind::scene, "output \"" + path + "\": the frame token \"" + token +
                                              "\" is too wide (expected at most " +
                                              std::to_string(k_max_token_digits) + " digits)");
        char buf[k_max_token_digits + 1];
        std::snprintf(buf, sizeof buf, "%0*d", static_cast<int>(digits), frame);
        return std::string(buf);
    };
    std::string out;
    for (std::size_t i = 0; i < path.size();) {
        if (path[i] == '#') {
            std::size_t j = i;
            while (j < path.size() && path[j] == '#') ++j;
            out += formatted(j - i, path.substr(i, j - i));
            i = j;
        } else if (path[i] == '%') {
            std::size_t j = i + 1;
            while (j < path.size() && std::isdigit(static_cast<unsigned char>(path[j]))) ++j;
            if (j < path.size() && path[j] == 'd') {
                // Width digits past 3 are a width past 31 (leading zeros aside): no stoi overflow.
                std::size_t width = 0;
                for (std::size_t k = i + 1; k < j; ++k)
                    width = std::min<std::size_t>(
                        width * 10 + static_cast<std::size_t>(path[k] - '0'), 1000);
                out += formatted(width, path.substr(i, j + 1 - i));
                i = j + 1;
            } else {
                out += path[i++];
            }
        } else {
            out += path[i++];
        }
    }
    return out;
}

Region parse_region(const std::string& text) {
    const std::vector<std::string> parts = split(text, ',');
    const std::string what = "option --region \"" + text + "\"";
    if (parts.size() != 4) throw Error(ErrorKind::scene, what + ": expected x0,y0,x1,y1");
    Region r{to_int(parts[0], what), to_int(parts[1], what), to_int(parts[2], what),
             to_int(parts[3], what)};
    if (r.x0 < 0 || r.y0 < 0 || r.empty())
        throw Error(ErrorKind::scene, what + ": expected 0 <= x0 < x1 and 0 <= y0 < y1");
    return r;
}

Region tile_region(int k, int columns, int rows, int width, int height) {
    const long long c = k % columns, r = k / columns;
    // Integer edges that cover the frame exactly: tile c spans [c·W/C, (c+1)·W/C), in 64 bits
    // (c·W overflowed an int for a 100000-column grid).
    auto edge = [](long long i, int size, int n) { return static_cast<int>(i * size / n); };
    return Region{edge(c, width, columns), edge(r, height, rows), edge(c + 1, width, columns),
                  edge(r + 1, height, rows)};
}

Region parse_tile(const std::string& tile, const std::string& tiles, int width, int height) {
    int columns = 1, rows = 0, k = 0;
    if (const std::size_t slash = tile.find('/'); slash != std::string::npos) {
        const std::string what = "option --tile \"" + tile + "\" (expected K/N)";
        k = to_int(tile.substr(0, slash), what);
        rows = to_int(tile.substr(slash + 1), what);
    } else {
        if (tiles.empty())
            throw Error(ErrorKind::scene, "option --tile K needs --tiles CxR (or use --tile K/N)");
        const std::string what = "option --tiles \"" + tiles + "\" (expected CxR)";
        const std::size_t x = tiles.find('x');
        if (x == std::string::npos) throw Error(ErrorKind::scene, what + ": no x");
        columns = to_int(tiles.substr(0, x), what);
        rows = to_int(tiles.substr(x + 1), what);
        k = to_int(tile, "option --tile \"" + tile + "\" (expected K)");
    }
    const std::string grid = std::to_string(columns) + "x" + std::to_string(rows);
    if (columns < 1 || rows < 1 || k < 0 || k >= static_cast<long long>(columns) * rows)
        throw Error(ErrorKind::scene, "option --tile: tile " + std::to_string(k) +
                                          " does not exist in a " + grid + " grid");
    // A grid finer than the image would have empty tiles, and an empty region is the whole frame.
    if (columns > width || rows > height)
        throw Error(ErrorKind::scene, "option --tiles: a " + grid + " grid is finer than the " +
                                          std::to_string(width) + "x" + std::to_string(height) +
                                          " image (expected at most one tile per pixel)");
    return tile_region(k, columns, rows, width, height);
}

int thread_budget(std::optional<int> requested) {
    if (requested && *requested > 0) return *requested;
    if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK"); slurm && *slurm) {
        const int n = std::atoi(slurm);
        if (n > 0) return n;
    }
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    return std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
}

long long peak_memory_bytes() {
    // VmHWM, the peak resident set of this process's own memory (proc(5)). Not getrusage's
    // ru_maxrss: Linux keeps that across execve, so glint started by a large process (a farm
    // wrapper holding 500 MB that forks and execs it) reported the wrapper's peak as its own,
    // and --max-memory 100M stopped it at once (exit 5, "peak 508 MiB").
    if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
        char line[256];
        long long kib = -1;
        while (kib < 0 && std::fgets(line, sizeof line, f))
            if (std::sscanf(line, "VmHWM: %lld kB", &kib) != 1) kib = -1;
        std::fclose(f);
        if (kib >= 0) return kib * 1024;
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<long long>(usage.ru_maxrss) * 1024; // Linux reports KiB
}

ProgressFormat parse_progress(const std::string& text, bool quiet, bool terminal) {
    ProgressFormat f;
    if (text == "auto")
        f = terminal ? ProgressFormat::tty : ProgressFormat::none;
    else if (text == "tty")
        f = ProgressFormat::tty;
    else if (text == "alf")
        f = ProgressFormat::alf;
    else if (text == "openjd")
        f = ProgressFormat::openjd;
    else if (text == "json")
        f = ProgressFormat::json;
    else if (text == "none")
        f = ProgressFormat::none;
    else
        throw Error(ErrorKind::scene, "option --progress: unknown format \"" + text +
                                          "\" (expected auto, tty, alf, openjd, json or none)");
    return quiet && f == ProgressFormat::tty ? ProgressFormat::none : f;
}

ProgressReporter::ProgressReporter(ProgressFormat format, std::vector<int> frames,
                                   double interval_seconds)
    : m_format(format), m_frames(std::move(frames)), m_interval(interval_seconds),
      m_start(now_seconds()) {
    if (m_frames.empty()) m_frames.push_back(0);
    m_last_time = m_start;
}

void ProgressReporter::begin_frame(std::size_t index) {
    m_index = std::min(index, m_frames.size() - 1);
    if (m_format != ProgressFormat::openjd) return;
    std::printf("openjd_status: rendering frame %d (%zu of %zu)\n", m_frames[m_index], m_index + 1,
                m_frames.size());
    std::fflush(stdout);
}

void ProgressReporter::update(int done, int total) {
    if (total > 0) report(static_cast<double>(std::clamp(done, 0, total)) / total);
}

void ProgressReporter::end_frame() {
    report(1.0);
    if (m_bar_open) std::fprintf(stderr, "\n"); // the log's next line starts on its own line
    m_bar_open = false;
}

void ProgressReporter::skip_frame(std::size_t index) {
    m_index = std::min(index, m_frames.size() - 1);
    if (m_format == ProgressFormat::openjd) {
        std::printf("openjd_status: frame %d skipped, its outputs are complete (%zu of %zu)\n",
                    m_frames[m_index], m_index + 1, m_frames.size());
        std::fflush(stdout);
    }
    report(1.0);
    if (m_bar_open) std::fprintf(stderr, "\n");
    m_bar_open = false;
}

void ProgressReporter::fail(const std::string& message) {
    if (m_bar_open) std::fprintf(stderr, "\n");
    m_bar_open = false;
    if (m_format != ProgressFormat::openjd) return;
    // One line: the runtime matches "^openjd_fail: (.+)$" line by line.
    std::printf("openjd_fail: %s\n", escape_control_characters(message).c_str());
    std::fflush(stdout);
}

void ProgressReporter::report(double frame_fraction) {
    if (m_format == ProgressFormat::none) return;
    // The whole list is 100 %: frame k of n spans [k/n, (k+1)/n).
    const double n = static_cast<double>(m_frames.size());
    const double pct = std::min(100.0, 100.0 * (static_cast<double>(m_index) + frame_fraction) / n);
    const int whole = static_cast<int>(std::floor(pct));
    const double t = now_seconds();
    if (whole < m_last_percent) return; // monotonic
    if (whole == m_last_percent && t - m_last_time < m_interval) return;
    m_last_percent = whole;
    m_last_time = t;
    switch (m_format) {
    case ProgressFormat::tty: {
        const int filled = whole / 5;
        std::fprintf(stderr, "\r[%.*s%*s] %3d%%", filled, "####################", 20 - filled, "",
                     whole);
        std::fflush(stderr);
        m_bar_open = true;
        return;
    }
    case ProgressFormat::alf:
        std::printf("ALF_PROGRESS %d%%\n", whole);
        break;
    case ProgressFormat::openjd:
        std::printf("openjd_progress: %.1f\n", pct);
        break;
    case ProgressFormat::json: {
        // pct and eta_s are the whole process's; frame and frame_pct the current frame's.
        const double elapsed = t - m_start;
        const double eta = pct > 0 ? elapsed * (100.0 - pct) / pct : 0.0;
        std::printf("{\"frame\": %d, \"frame_index\": %zu, \"frames\": %zu, \"frame_pct\": "
                    "%.1f, \"pct\": %.1f, \"eta_s\": %.1f}\n",
                    m_frames[m_index], m_index, m_frames.size(), 100.0 * frame_fraction, pct, eta);
        break;
    }
    case ProgressFormat::none:
        return;
    }
    std::fflush(stdout);
}

double parse_duration(const std::string& text) {
    const std::string what = "option --time-limit \"" + text + "\"";
    if (text.empty()) throw Error(ErrorKind::scene, what + ": empty");
    const char unit = text.back();
    if (!std::isdigit(static_cast<unsigned char>(unit)) && unit != 's' && unit != 'm' &&
        unit != 'h')
        throw Error(ErrorKind::scene, what + ": expected a number of seconds, or s, m, h");
    const double scale = unit == 'h' ? 3600 : unit == 'm' ? 60 : 1;
    const std::string digits =
        std::isdigit(static_cast<unsigned char>(unit)) ? text : text.substr(0, text.size() - 1);
    const double v = to_int(digits, what);
    if (v <= 0) throw Error(ErrorKind::scene, what + ": expected a positive duration");
    return v * scale;
}

long long parse_bytes(const std::string& text, const std::string& option, bool zero) {
    const std::string what = "option " + option + " \"" + text + "\"";
    if (text.empty()) throw Error(ErrorKind::scene, what + ": empty");
    const char unit = static_cast<char>(std::toupper(static_cast<unsigned char>(text.back())));
    if (!std::isdigit(static_cast<unsigned char>(unit)) && unit != 'G' && unit != 'M' &&
        unit != 'K')
        throw Error(ErrorKind::scene, what + ": expected bytes, or K, M, G");
    const long long scale = unit == 'G'   ? 1LL << 30
                            : unit == 'M' ? 1LL << 20
                            : unit == 'K' ? 1LL << 10
                                          : 1;
    const std::string digits = scale == 1 ? text : text.substr(0, text.size() - 1);
    const long long v = to_int(digits, what);
    if (v < 0 || (v == 0 && !zero))
        throw Error(ErrorKind::scene,
                    what + (zero ? ": expected a size >= 0" : ": expected a positive size"));
    return v * scale;
}

void install_signal_handlers(SignalState& state) {
    g_signal_state = &state;
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    for (int sig : {SIGTERM, SIGINT, SIGUSR1}) sigaction(sig, &action, nullptr);
}

} // namespace glint::cli
