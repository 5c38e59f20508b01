#pragma once
// Who may write the code glint loads (docs/plugins.md, "Trust"): a plugin runs with the
// rights of the user who renders, so its file, its folder and every folder above that must be
// writable by no one else than that user and root. Otherwise another user could put code there
// (or rename a folder on the way to it and put another one in its place).
#include <string>
#include <sys/stat.h>

namespace glint {

// Empty when `st` (of a file or folder) is owned by root or the effective user and writable by
// neither its group nor every user; otherwise why not, e.g. "writable by every user (mode
// 0777)". `sticky_ok`: a sticky folder (like /tmp) may be writable by others, because they can
// rename or remove only what they own (used for the folders above a plugin folder).
std::string untrusted_reason(const struct stat& st, bool sticky_ok = false);

// Empty when the plugin folder `folder` and every folder above its real path pass
// untrusted_reason; otherwise the complete message naming the folder at fault.
std::string untrusted_folder_message(const std::string& folder);

// The sentence every refusal ends with.
inline constexpr const char* k_trust_rule =
    "glint loads plugins only from files and folders that no user but you and root can write "
    "(docs/plugins.md, \"Trust\")";

} // namespace glint
