#pragma once
// Render-farm helpers for the CLI: frame lists, output name templates, tiles, the thread budget
// a scheduler gave us, progress lines and signals.
#include "glint/image/film.h"

#include <atomic>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

namespace glint::cli {

// README "Limits": frame numbers (as --frame) and the frames of one --frames list.
inline constexpr int k_max_frame_number = 1'000'000'000;
inline constexpr std::size_t k_max_frames = 1'000'000;

// "1-100x2,150,200-210" -> 1, 3, ..., 99, 150, 200, ..., 210 (in the order written, no
// duplicates). Throws Error(scene) on a malformed list, a frame beyond +-k_max_frame_number or
// more than k_max_frames frames.
std::vector<int> parse_frames(const std::string& spec);

// True if `path` names the frame: a run of '#' (zero-padded to its length) or printf's %d/%0Nd.
bool has_frame_token(const std::string& path);
std::string expand_frame(const std::string& path, int frame);

// "x0,y0,x1,y1" (pixels, half-open, top-left origin).
Region parse_region(const std::string& text);
// Tile K (0-based) of a C×R grid over a width×height frame, row-major from the top-left.
Region tile_region(int k, int columns, int rows, int width, int height);
// --tile K/N (N horizontal bands), or --tile K with --tiles CxR; throws Error(scene) with a usage
// message for malformed numbers, a tile outside the grid or a grid finer than the image.
Region parse_tile(const std::string& tile, const std::string& tiles, int width, int height);

// Threads we may use: --threads N > 0, else SLURM_CPUS_PER_TASK, else the CPU affinity mask
// (never more than the job was given).
int thread_budget(std::optional<int> requested);

// Peak resident set size of this process since it started (or last exec'd), in bytes.
long long peak_memory_bytes();

enum class ProgressFormat { none, tty, alf, openjd, json };
// auto|tty|alf|openjd|json|none. auto is the bar when stderr (where the bar is drawn) is a
// terminal and nothing otherwise: machine formats only when asked for (README "Farm"). -q
// silences auto and tty; a machine format asked for by name stays, it is the job's protocol.
ProgressFormat parse_progress(const std::string& text, bool quiet, bool terminal);

// Progress of one process over all its frames: 0 -> 100 % once for a frame list, monotonic,
// a line about every whole percent (or every `interval` seconds): a bar on stderr for tty,
// flushed lines on stdout otherwise. openjd also prints openjd_status lines (a frame starts or
// is skipped) and openjd_fail (the error that ends the process): Open Job Description's stdout
// messages "openjd_<kind>: <message>" (OpenJD sessions, ActionMonitoringFilter).
class ProgressReporter {
  public:
    ProgressReporter(ProgressFormat format, std::vector<int> frames,
                     double interval_seconds = 10.0);
    // Frame `index` of the list starts (openjd: a status line).
    void begin_frame(std::size_t index);
    // `done` of `total` tiles of the current frame are finished.
    void update(int done, int total);
    // The current frame is finished, or was skipped (its outputs exist).
    void end_frame();
    void skip_frame(std::size_t index);
    // The process fails with `message` (openjd: openjd_fail; the other formats print nothing).
    void fail(const std::string& message);

  private:
    void report(double frame_fraction);
    ProgressFormat m_format;
    std::vector<int> m_frames;
    double m_interval;
    std::size_t m_index = 0;
    bool m_bar_open = false;
    int m_last_percent = -1;
    double m_last_time = 0.0;
    double m_start = 0.0;
};

// SIGTERM / SIGINT / SIGUSR1 set `cancel` and record the signal; every stage polls it through a
// StopToken (glint/core/stop.h). A signal handler can only reach static state: this is the one
// process-wide flag, kept in src/cli/ where the process is owned.
struct SignalState {
    std::atomic<bool> cancel{false};
    std::atomic<int> signal{0};
    std::atomic<int> limit{0}; // a StopLimit: cancel came from --time-limit / --max-memory
};

// "90", "90s", "15m", "2h" -> seconds; "512M", "2G", "1048576" -> bytes.
double parse_duration(const std::string& text);
// `option` names the option in errors; `zero` allows 0 (--texture-cache-size 0: no cache).
long long parse_bytes(const std::string& text, const std::string& option = "--max-memory",
                      bool zero = false);
void install_signal_handlers(SignalState& state);

} // namespace glint::cli
