#pragma once
// An empty folder for the files one end-to-end test writes: <tmp>/<prefix><name><pid>, emptied
// first, so reruns and parallel test processes never see each other's files.
#include <filesystem>
#include <string>

#include <unistd.h>

namespace glint::test {

inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / (prefix + name + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace glint::test
