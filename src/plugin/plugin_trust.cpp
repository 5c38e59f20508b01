#include "plugin/plugin_trust.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace glint {

namespace fs = std::filesystem;

std::string untrusted_reason(const struct stat& st, bool sticky_ok) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    if (st.st_uid != 0 && st.st_uid != ::geteuid())
        return "owned by user " + std::to_string(st.st_uid) + ", not by you or root";
    if (sticky_ok && (st.st_mode & S_ISVTX)) return "";
    if (st.st_mode & S_IWOTH) return std::string("writable by every user (mode ") + mode + ")";
    if (st.st_mode & S_IWGRP) return std::string("writable by its group (mode ") + mode + ")";
    return "";
}

std::string untrusted_folder_message(const std::string& folder) {
    std::error_code ec;
    const fs::path real = fs::canonical(folder, ec);
    if (ec) return ""; // a folder that does not exist holds no plugins; find() skips it
    bool first = true;
    for (fs::path p = real;; p = p.parent_path()) {
        struct stat st {};
        if (::stat(p.c_str(), &st) != 0)
            return "plugin folder \"" + folder + "\": cannot check \"" + p.string() + "\"; " +
                   k_trust_rule;
        const std::string why = untrusted_reason(st, !first);
        if (!why.empty())
            return "plugin folder \"" + folder + "\": " +
                   (first ? why : "the folder above it, \"" + p.string() + "\", is " + why) + "; " +
                   k_trust_rule;
        first = false;
        if (p == p.root_path()) break;
    }
    return "";
}

} // namespace glint
