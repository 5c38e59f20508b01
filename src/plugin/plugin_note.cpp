#include "plugin/plugin_note.h"

#include <elf.h>
#include <sys/stat.h>
#include <unistd.h>

#include <charconv>
#include <cstring>
#include <vector>

namespace glint {

namespace {

#if defined(__x86_64__)
constexpr unsigned k_machine = EM_X86_64;
#elif defined(__aarch64__)
constexpr unsigned k_machine = EM_AARCH64;
#else
#error "glint's plugin note reader knows x86-64 and AArch64 only"
#endif

// Reads exactly `size` bytes at `offset`; false when the file is shorter.
bool read_at(int fd, void* out, std::size_t size, std::uint64_t offset) {
    auto* p = static_cast<char*>(out);
    while (size > 0) {
        const ssize_t n = ::pread(fd, p, size, static_cast<off_t>(offset));
        if (n <= 0) return false;
        p += n;
        size -= static_cast<std::size_t>(n);
        offset += static_cast<std::uint64_t>(n);
    }
    return true;
}

bool within(std::uint64_t offset, std::uint64_t size, std::uint64_t file_size) {
    return offset <= file_size && size <= file_size - offset;
}

std::optional<PluginKind> kind_named(const std::string& name) {
    for (PluginKind k :
         {PluginKind::material, PluginKind::light, PluginKind::texture, PluginKind::integrator})
        if (name == to_string(k)) return k;
    return std::nullopt;
}

// "abi=N kind=K type=T", the text GLINT_PLUGIN_NOTE_TEXT writes.
std::optional<PluginNote> parse_text(const std::string& text) {
    PluginNote note;
    std::string kind;
    std::size_t pos = 0;
    for (const char* key : {"abi=", "kind=", "type="}) {
        if (text.compare(pos, std::strlen(key), key) != 0) return std::nullopt;
        pos += std::strlen(key);
        const std::size_t end = std::min(text.find(' ', pos), text.size());
        const std::string value = text.substr(pos, end - pos);
        if (value.empty()) return std::nullopt;
        if (key[0] == 'a') {
            const auto [ptr, ec] =
                std::from_chars(value.data(), value.data() + value.size(), note.abi_version);
            if (ec != std::errc() || ptr != value.data() + value.size()) return std::nullopt;
        } else if (key[0] == 'k') {
            kind = value;
        } else {
            note.type = value;
        }
        pos = end + 1;
    }
    if (pos <= text.size()) return std::nullopt; // trailing text
    const auto k = kind_named(kind);
    if (!k) return std::nullopt;
    note.kind = *k;
    return note;
}

} // namespace

std::optional<PluginNote> read_plugin_note(int fd, std::string& why) {
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        why = "not a regular file";
        return std::nullopt;
    }
    const auto file_size = static_cast<std::uint64_t>(st.st_size);
    Elf64_Ehdr eh{};
    if (!read_at(fd, &eh, sizeof eh, 0) || std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) {
        why = "not an ELF file";
        return std::nullopt;
    }
    if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_ident[EI_DATA] != ELFDATA2LSB ||
        eh.e_type != ET_DYN || eh.e_machine != k_machine) {
        why = "not a shared library for this machine";
        return std::nullopt;
    }
    why = "no .note.glint section";
    if (eh.e_shentsize != sizeof(Elf64_Shdr) || eh.e_shnum == 0 || eh.e_shstrndx >= eh.e_shnum ||
        !within(eh.e_shoff, std::uint64_t(eh.e_shnum) * sizeof(Elf64_Shdr), file_size))
        return std::nullopt;
    std::vector<Elf64_Shdr> sections(eh.e_shnum);
    if (!read_at(fd, sections.data(), sections.size() * sizeof(Elf64_Shdr), eh.e_shoff))
        return std::nullopt;
    const Elf64_Shdr& names = sections[eh.e_shstrndx];
    // Section names are short; a name table of more than 1 MiB is not a compiler's.
    if (names.sh_size > (1u << 20) || !within(names.sh_offset, names.sh_size, file_size))
        return std::nullopt;
    std::string table(names.sh_size, '\0');
    if (!read_at(fd, table.data(), table.size(), names.sh_offset)) return std::nullopt;
    for (const Elf64_Shdr& s : sections) {
        if (s.sh_type != SHT_NOTE || s.sh_name >= table.size() ||
            std::strcmp(table.c_str() + s.sh_name, ".note.glint") != 0)
            continue;
        if (s.sh_size > 4096 || !within(s.sh_offset, s.sh_size, file_size)) return std::nullopt;
        std::vector<char> bytes(s.sh_size);
        if (!read_at(fd, bytes.data(), bytes.size(), s.sh_offset)) return std::nullopt;
        Elf64_Nhdr nh{};
        if (bytes.size() < sizeof nh) return std::nullopt;
        std::memcpy(&nh, bytes.data(), sizeof nh);
        const std::size_t name_at = sizeof nh;
        const std::size_t desc_at = name_at + ((std::size_t(nh.n_namesz) + 3) & ~std::size_t(3));
        if (nh.n_namesz != 6 || desc_at > bytes.size() || nh.n_descsz == 0 ||
            nh.n_descsz > bytes.size() - desc_at ||
            std::memcmp(bytes.data() + name_at, "glint", 6) != 0 ||
            bytes[desc_at + nh.n_descsz - 1] != '\0') {
            why = "a malformed .note.glint section";
            return std::nullopt;
        }
        const auto note = parse_text(std::string(bytes.data() + desc_at));
        if (!note) why = "a malformed .note.glint section";
        return note;
    }
    return std::nullopt;
}

} // namespace glint
