#include "farm.h"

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
            first = to_int(range.substr(0, dash), what);
            last = to_int(range.substr(dash + 1), what);
        } else {
            first = last = to_int(range, what);
        }
        if (last < first) throw Error(ErrorKind::scene, what + ": range ends before it starts");
        if ((last - first) / step > 1000000)
            throw Error(ErrorKind::scene, what + ": more than a million frames");
        for (int f = first; f <= last; f += step)
            if (seen.insert(f).second) frames.push_back(f);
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
    std::string out;
    for (std::size_t i = 0; i < path.size();) {
        if (path[i] == '#') {
            std::size_t j = i;
            while (j < path.size() && path[j] == '#') ++j;
            char buf[32];
            std::snprintf(buf, sizeof buf, "%0*d", static_cast<int>(j - i), frame);
            out += buf;
            i = j;
        } else if (path[i] == '%') {
            std::size_t j = i + 1;
            while (j < path.size() && std::isdigit(static_cast<unsigned char>(path[j]))) ++j;
            if (j < path.size() && path[j] == 'd') {
                const std::string width = path.substr(i + 1, j - i - 1);
                char buf[32];
                std::snprintf(buf, sizeof buf, "%0*d", width.empty() ? 0 : std::stoi(width), frame);
                out += buf;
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
    const int c = k % columns, r = k / columns;
    // Integer edges that cover the frame exactly: tile c spans [c·W/C, (c+1)·W/C).
    return Region{c * width / columns, r * height / rows, (c + 1) * width / columns,
                  (r + 1) * height / rows};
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
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<long long>(usage.ru_maxrss) * 1024; // Linux reports KiB
}

ProgressFormat parse_progress(const std::string& text) {
    if (text == "auto") return isatty(STDOUT_FILENO) ? ProgressFormat::tty : ProgressFormat::alf;
    if (text == "tty") return ProgressFormat::tty;
    if (text == "alf") return ProgressFormat::alf;
    if (text == "openjd") return ProgressFormat::openjd;
    if (text == "json") return ProgressFormat::json;
    if (text == "none") return ProgressFormat::none;
    throw Error(ErrorKind::scene, "option --progress: unknown format \"" + text +
                                      "\" (expected auto, tty, alf, openjd, json or none)");
}

ProgressReporter::ProgressReporter(ProgressFormat format, int frame, double interval_seconds)
    : m_format(format), m_frame(frame), m_interval(interval_seconds), m_start(now_seconds()) {
    m_last_time = m_start;
}

void ProgressReporter::update(int done, int total) {
    if (m_format == ProgressFormat::none || total <= 0) return;
    const double pct = 100.0 * done / total;
    const int whole = static_cast<int>(std::floor(pct));
    const double t = now_seconds();
    if (whole <= m_last_percent && t - m_last_time < m_interval) return;
    if (whole < m_last_percent) return; // monotonic
    m_last_percent = whole;
    m_last_time = t;
    switch (m_format) {
    case ProgressFormat::tty: {
        const int filled = whole / 5;
        std::fprintf(stderr, "\r[%.*s%*s] %3d%%", filled, "####################", 20 - filled, "",
                     whole);
        std::fflush(stderr);
        return;
    }
    case ProgressFormat::alf:
        std::printf("ALF_PROGRESS %d%%\n", whole);
        break;
    case ProgressFormat::openjd:
        std::printf("openjd_progress: %.1f\n", pct);
        break;
    case ProgressFormat::json: {
        const double elapsed = t - m_start;
        const double eta = pct > 0 ? elapsed * (100.0 - pct) / pct : 0.0;
        std::printf("{\"frame\": %d, \"pct\": %.1f, \"eta_s\": %.1f}\n", m_frame, pct, eta);
        break;
    }
    case ProgressFormat::none:
        return;
    }
    std::fflush(stdout);
}

void ProgressReporter::finish() {
    if (m_format == ProgressFormat::tty) std::fprintf(stderr, "\n");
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

long long parse_bytes(const std::string& text) {
    const std::string what = "option --max-memory \"" + text + "\"";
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
    if (v <= 0) throw Error(ErrorKind::scene, what + ": expected a positive size");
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
