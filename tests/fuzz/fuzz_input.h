#pragma once
// libFuzzer harness shared by the fuzz targets (tests/fuzz/README.md): the input becomes a file
// with the extension the loader dispatches on, in a folder of this process, and the loader runs
// on it. glint::Error is the loader's documented answer to bad input; anything else escaping
// (std::bad_alloc, std::out_of_range, a crash, a sanitizer report) is a finding.
#include "glint/core/error.h"
#include "glint/core/stop.h"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <unistd.h>

namespace glint::fuzz {

// The path of this process's input file with `extension` (".yaml", ".glb", ...).
inline std::string input_path(const char* extension) {
    static const std::filesystem::path folder = [] {
        std::filesystem::path p =
            std::filesystem::temp_directory_path() / ("glint-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(p);
        return p;
    }();
    return (folder / (std::string("input") + extension)).string();
}

inline std::string write_input(const std::uint8_t* data, std::size_t size, const char* extension) {
    const std::string path = input_path(extension);
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

// A StopToken that fires after `seconds`, as the CLI's --time-limit does: a scene that never
// ends (POV-Ray's #while is a loop of the scene's own choosing) is stopped the documented way,
// Error(interrupted), not counted as a finding; an input that ignores the stop still reaches
// libFuzzer's -timeout.
class Deadline {
  public:
    explicit Deadline(double seconds)
        : m_token(m_cancel, m_limit, 0), m_timer([this, seconds] {
              std::unique_lock<std::mutex> lock(m_mutex);
              if (!m_done_cv.wait_for(lock, std::chrono::duration<double>(seconds),
                                      [this] { return m_done; }))
                  m_cancel.store(true);
          }) {}
    ~Deadline() {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_done = true;
        }
        m_done_cv.notify_one();
        m_timer.join();
    }
    const StopToken* token() const { return &m_token; }

  private:
    std::atomic<bool> m_cancel{false};
    std::atomic<int> m_limit{0};
    StopToken m_token;
    std::mutex m_mutex;
    std::condition_variable m_done_cv;
    bool m_done = false;
    std::thread m_timer;
};

// Runs `load` and accepts only a normal return or glint::Error.
template <typename Load> void expect_only_glint_errors(Load&& load) {
    try {
        load();
    } catch (const Error&) {
        // Bad input reported the documented way: file:line:col and an exit code.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "finding: %s escaped the loader: %s\n", typeid(e).name(), e.what());
        std::abort();
    }
}

} // namespace glint::fuzz
