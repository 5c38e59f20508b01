#include "glint/image/exr_file.h"

#include "glint/core/error.h"
#include "glint/core/read_failure.h"
#include "glint/image/aov.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <Imath/half.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <unistd.h>
#include <vector>

namespace glint {

namespace {

using Imath::Box2i;
using Imath::V2f;
using Imath::V2i;

// The address OpenEXR takes as a slice's pixel (0, 0), for samples `offset` bytes into each
// pixel of `data`, whose first pixel is at image coordinates `origin`: data + offset −
// origin.x·xs − origin.y·ys. It lies outside the buffer whenever the data window does not start
// at (0, 0), so it is formed in wrapping unsigned arithmetic, as OpenEXR adds x·xs + y·ys back:
// pointer arithmetic out of the buffer is undefined, and a fuzzed data window starting near
// y = −2^31 made it overflow the address space (UBSan, fuzz_exr;
// tests/fuzz/regressions/exr/window-origin-pointer-overflow.exr).
char* slice_base(void* data, std::size_t offset, V2i origin, std::size_t xs, std::size_t ys) {
    const auto wrapped = [](int v) {
        return static_cast<std::uintptr_t>(static_cast<std::intptr_t>(v));
    };
    const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(data) + offset -
                              wrapped(origin.x) * xs - wrapped(origin.y) * ys;
    return reinterpret_cast<char*>(at);
}

// Slices addressing `rgb` (3 samples of type T per pixel, `width` pixels per row, whose pixel
// (0, 0) is at image coordinates `origin`), as OpenEXR frame buffers want: base + x·xStride +
// y·yStride for absolute (x, y) (OpenEXR "ReadingAndWritingImageFiles", §Writing an RGBA Image
// File). `channels` go to the first samples of each pixel in order: R, G, B, or a lone Y.
template <typename T>
Imf::FrameBuffer rgb_frame_buffer(T* rgb, int width, V2i origin,
                                  std::initializer_list<const char*> channels = {"R", "G", "B"}) {
    const std::size_t xs = 3 * sizeof(T), ys = xs * static_cast<std::size_t>(width);
    Imf::FrameBuffer fb;
    std::size_t offset = 0;
    for (const char* name : channels)
        fb.insert(name, Imf::Slice(std::is_same_v<T, half> ? Imf::HALF : Imf::FLOAT,
                                   slice_base(rgb, sizeof(T) * offset++, origin, xs, ys), xs, ys));
    return fb;
}

// Slices for `n` channels of type T stored interleaved per pixel (the film's alpha and AOV
// layers), addressed as rgb_frame_buffer's.
template <typename T>
void insert_slices(Imf::FrameBuffer& fb, T* data, std::size_t n, int width, V2i origin,
                   const std::vector<std::string>& names) {
    const std::size_t xs = n * sizeof(T), ys = xs * static_cast<std::size_t>(width);
    for (std::size_t c = 0; c < names.size(); ++c)
        fb.insert(names[c], Imf::Slice(std::is_same_v<T, half> ? Imf::HALF : Imf::FLOAT,
                                       slice_base(data, sizeof(T) * c, origin, xs, ys), xs, ys));
}

// The film's AOV layers in the order written, as "Z;P.X,P.Y,P.Z;...": OpenEXR keeps channels
// sorted by name, so this attribute is what gives a file read back its layers as rendered.
constexpr const char* k_layers_attribute = "glint:layers";

std::string layer_list(const Film& film) {
    std::string out;
    for (const FilmLayer& l : film.layers) {
        if (!out.empty()) out += ';';
        for (std::size_t c = 0; c < l.channels.size(); ++c) out += (c ? "," : "") + l.channels[c];
    }
    return out;
}

// The layers named by `list` whose channels are all in the header; without a list, every
// channel other than R, G, B, A and Y, grouped by the part of its name before the last '.'.
std::vector<std::vector<std::string>> layers_of(const Imf::Header& h, const std::string* list,
                                                const std::string& path) {
    std::vector<std::vector<std::string>> out;
    if (list) {
        // Each channel is one layer's: a list naming one twice would have every reader allocate
        // a buffer of the data window per mention, beyond what the file's size bounds.
        std::set<std::string> listed;
        std::size_t start = 0;
        while (start <= list->size()) {
            const std::size_t end = std::min(list->find(';', start), list->size());
            std::vector<std::string> channels;
            std::size_t c0 = start;
            while (c0 < end) {
                const std::size_t c1 = std::min(list->find(',', c0), end);
                channels.push_back(list->substr(c0, c1 - c0));
                if (!listed.insert(channels.back()).second)
                    throw Error(ErrorKind::scene, "image \"" + path +
                                                      "\": cannot be read (its layer list names "
                                                      "channel \"" +
                                                      channels.back() + "\" twice)");
                c0 = c1 + 1;
            }
            const bool present =
                !channels.empty() && std::all_of(channels.begin(), channels.end(), [&](auto& c) {
                    return h.channels().findChannel(c) != nullptr;
                });
            if (present) out.push_back(std::move(channels));
            start = end + 1;
        }
        return out;
    }
    std::string previous;
    for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
        const std::string name = it.name();
        if (name == "R" || name == "G" || name == "B" || name == "A" || name == "Y") continue;
        const std::size_t dot = name.rfind('.');
        const std::string layer = dot == std::string::npos ? name : name.substr(0, dot);
        if (out.empty() || layer != previous || dot == std::string::npos) out.emplace_back();
        out.back().push_back(name);
        previous = layer;
    }
    return out;
}

std::map<std::string, std::string> string_attributes(const Imf::Header& header) {
    std::map<std::string, std::string> out;
    for (auto it = header.begin(); it != header.end(); ++it)
        if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
            out[it.name()] = s->value();
    return out;
}

// An OpenEXR stream on a file descriptor that remembers the first failed write. OpenEXR writes
// the line offset table in OutputFile's destructor and swallows any exception there, and
// std::ofstream drops the errors of its last flush, so a write that failed at the end (a full
// disk, EFBIG) went unnoticed; here every byte goes through pwrite and its result is kept.
class FdOStream : public Imf::OStream {
  public:
    FdOStream(int fd, const std::string& name) : Imf::OStream(name.c_str()), m_fd(fd) {}

    void write(const char c[], int n) override {
        while (n > 0) {
            const ssize_t w =
                ::pwrite(m_fd, c, static_cast<std::size_t>(n), static_cast<off_t>(m_position));
            if (w < 0 && errno == EINTR) continue;
            if (w < 0) {
                if (m_errno == 0) m_errno = errno;
                throw std::runtime_error(std::strerror(errno));
            }
            c += w;
            n -= static_cast<int>(w);
            m_position += static_cast<std::uint64_t>(w);
        }
    }
    std::uint64_t tellp() override { return m_position; }
    void seekp(std::uint64_t pos) override { m_position = pos; }
    int error() const { return m_errno; }

  private:
    int m_fd;
    std::uint64_t m_position = 0;
    int m_errno = 0;
};

Imath::M44f to_m44f(const Mat4d& m) {
    Imath::M44f out;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out[i][j] = static_cast<float>(m[i][j]);
    return out;
}

Imf::Compression to_imf(ExrMethod m) {
    switch (m) {
    case ExrMethod::none:
        return Imf::NO_COMPRESSION;
    case ExrMethod::rle:
        return Imf::RLE_COMPRESSION;
    case ExrMethod::zips:
        return Imf::ZIPS_COMPRESSION;
    case ExrMethod::zip:
        return Imf::ZIP_COMPRESSION;
    case ExrMethod::piz:
        return Imf::PIZ_COMPRESSION;
    }
    return Imf::ZIP_COMPRESSION;
}

// The standard attributes that are set (ImfStandardAttributes.h): each with its own type.
void add_standard_attributes(Imf::Header& header, const StandardAttributes& a) {
    if (a.frames_per_second) Imf::addFramesPerSecond(header, Imf::Rational(*a.frames_per_second));
    if (a.world_to_camera) Imf::addWorldToCamera(header, to_m44f(*a.world_to_camera));
    if (a.world_to_ndc) Imf::addWorldToNDC(header, to_m44f(*a.world_to_ndc));
    if (!a.cap_date.empty()) Imf::addCapDate(header, a.cap_date);
    if (a.utc_offset) Imf::addUtcOffset(header, *a.utc_offset);
    if (!a.owner.empty()) Imf::addOwner(header, a.owner);
}

} // namespace

void write_exr_file(const std::string& file, const Film& film, const ExrWriteSettings& settings) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0)
        throw Error(ErrorKind::output, "output \"" + file + "\": cannot open for writing (" +
                                           std::strerror(errno) + ")");
    try {
        write_exr_file(fd, file, film, settings);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0)
        throw Error(ErrorKind::output,
                    "output \"" + file + "\": cannot close (" + std::strerror(errno) + ")");
}

void write_exr_file(int fd, const std::string& name, const Film& film,
                    const ExrWriteSettings& settings) {
    const Region w =
        settings.window.empty() ? Region{0, 0, film.width, film.height} : settings.window;
    Imf::Header header(Box2i(V2i(0, 0), V2i(film.width - 1, film.height - 1)),
                       Box2i(V2i(w.x0, w.y0), V2i(w.x1 - 1, w.y1 - 1)));
    header.compression() = to_imf(settings.compression.method);
    header.zipCompressionLevel() = settings.compression.zip_level;
    const Imf::PixelType type = settings.half_float ? Imf::HALF : Imf::FLOAT;
    // Colour (a file of one AOV has none), coverage A (premultiplied colour, as OpenEXR's
    // Technical Introduction defines RGBA), then the AOV layers.
    const bool colour = !film.rgb.empty(), alpha = settings.alpha && !film.alpha.empty();
    if (colour)
        for (const char* channel : {"R", "G", "B"})
            header.channels().insert(channel, Imf::Channel(type));
    if (alpha) header.channels().insert("A", Imf::Channel(type));
    // Cryptomatte ids are bit patterns (docs/aovs.md "Cryptomatte"): always 32-bit float.
    const auto layer_type = [&](const FilmLayer& l) {
        return is_cryptomatte_channel(l.channels.front()) ? Imf::FLOAT : type;
    };
    for (const FilmLayer& l : film.layers)
        for (const std::string& c : l.channels)
            header.channels().insert(c, Imf::Channel(layer_type(l)));
    if (!film.layers.empty())
        header.insert(k_layers_attribute, Imf::StringAttribute(layer_list(film)));
    // The rendering space's primaries and white (glint/image/colour_config.h).
    if (const auto& c = settings.chromaticities) {
        const auto xy = [&](int i) {
            return V2f(static_cast<float>((*c)[2 * i]), static_cast<float>((*c)[2 * i + 1]));
        };
        Imf::addChromaticities(header, Imf::Chromaticities(xy(0), xy(1), xy(2), xy(3)));
    }
    for (const auto& [key, value] : settings.attributes)
        header.insert(key, Imf::StringAttribute(value));
    add_standard_attributes(header, settings.standard);
    FdOStream stream(fd, name);
    try {
        // OpenEXR's own pool: compression runs on it while this thread waits.
        const int workers = settings.threads > 1 ? settings.threads : 0;
        if (workers > Imf::globalThreadCount()) Imf::setGlobalThreadCount(workers);
        {
            Imf::OutputFile out(stream, header, workers);
            // OpenEXR converts pixel types when reading but not when writing: half channels
            // need half slices (rounded to nearest by Imath's half constructor).
            // No Inf may reach an output (architecture: numerics): half's largest finite
            // value is 65504 (IEEE 754 binary16) and larger floats would round to +Inf;
            // clamp instead. The film itself is finite (the renderer drops non-finite
            // samples).
            static constexpr float k_half_max = 65504.0f;
            auto to_half = [](const std::vector<float>& values) {
                std::vector<half> h;
                h.reserve(values.size());
                for (float v : values) h.emplace_back(std::clamp(v, -k_half_max, k_half_max));
                return h;
            };
            // Every buffer stays alive until writePixels has read it.
            std::vector<std::vector<half>> halves;
            Imf::FrameBuffer fb;
            auto add = [&](const std::vector<float>& values, const std::vector<std::string>& names,
                           bool full_float = false) {
                if (settings.half_float && !full_float) {
                    halves.push_back(to_half(values));
                    insert_slices(fb, halves.back().data(), names.size(), film.width, V2i(0, 0),
                                  names);
                } else {
                    insert_slices(fb, const_cast<float*>(values.data()), names.size(), film.width,
                                  V2i(0, 0), names);
                }
            };
            halves.reserve(2 + film.layers.size()); // no reallocation: slices point into them
            if (colour) add(film.rgb, {"R", "G", "B"});
            if (alpha) add(film.alpha, {"A"});
            for (const FilmLayer& l : film.layers)
                add(l.data, l.channels, layer_type(l) == Imf::FLOAT);
            out.setFrameBuffer(fb);
            out.writePixels(w.height());
        } // the destructor writes the line offset table
        if (stream.error() != 0)
            throw Error(ErrorKind::output, "output \"" + name + "\": cannot write (" +
                                               std::strerror(stream.error()) + ")");
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        if (stream.error() != 0)
            throw Error(ErrorKind::output, "output \"" + name + "\": cannot write (" +
                                               std::strerror(stream.error()) + ")");
        throw Error(ErrorKind::output, "output \"" + name + "\": write failed (" + e.what() + ")");
    }
}

namespace {

// The most a byte of each compression can expand to, for the bound below: deflate (ZIP, ZIPS,
// PXR24) at most 1032:1 (zlib's maximum, "zlib Technical Details", RFC 1951 §3.2.5: a
// 258-byte match in under two bits); RLE 128 bytes from 2 (OpenEXR "Technical Introduction",
// data compression); PIZ's Huffman run codes under 500:1 (a run of 255 16-bit symbols in at
// least 9 bits), bounded here by deflate's figure; B44 32:14 (B44A 32:3). DWAA and DWAB
// ("OpenEXR Technical Introduction", DWA) hold each chunk as four streams: the channels it
// cannot code lossily deflated; the others' DCT coefficients, AC Huffman-coded or deflated and
// DC deflated; alpha-like channels run-length coded, then deflated. Every stream is at most
// deflate's 1032:1, and what it expands to is at most 64 samples per 2 bytes: a DC value
// stands for an 8 x 8 block of one channel, an RLE run for 128 bytes. So 64 x 1032. Measured:
// a 4096 x 4096 RGBA half image of one colour (oiiotool --compression dwab) is 13,500:1, more
// than deflate's bound, so DWA needs its own.
double max_expansion(Imf::Compression c) {
    switch (c) {
    case Imf::NO_COMPRESSION:
        return 1.0;
    case Imf::RLE_COMPRESSION:
        return 64.0;
    case Imf::ZIPS_COMPRESSION:
    case Imf::ZIP_COMPRESSION:
    case Imf::PXR24_COMPRESSION:
    case Imf::PIZ_COMPRESSION:
        return 1032.0;
    case Imf::B44_COMPRESSION:
    case Imf::B44A_COMPRESSION:
        return 32.0 / 3.0;
    case Imf::DWAA_COMPRESSION:
    case Imf::DWAB_COMPRESSION:
    default: // a method newer than this list (check_header refuses unknown ones): the largest
        return 64.0 * 1032.0;
    }
}

// What one part's header says about the pixels it holds (collected by check_header below).
struct PartClaims {
    Box2i data, display;
    bool has_data = false, has_display = false;
    int compression = -1;     // OpenEXR's numbering (Imf::Compression); -1: not given
    std::size_t channels = 0; // entries of the channel list
};

// The size of an attribute value of a fixed-size type ("OpenEXR File Layout", Attribute Data
// Types), or -1 for the types whose values vary (string, chlist, preview, vectors, opaque ones).
int fixed_size_of(const std::string& type) {
    static const std::map<std::string, int> sizes = {
        {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
        {"compression", 1}, {"double", 8},   {"envmap", 1},
        {"float", 4},       {"int", 4},      {"keycode", 28},
        {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
        {"m44f", 64},       {"m44d", 128},   {"rational", 8},
        {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
        {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
        {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
    const auto it = sizes.find(type);
    return it == sizes.end() ? -1 : it->second;
}

// A window's pixel count (OpenEXR windows are inclusive int boxes). Each side is at most 2^32,
// so the count reaches 2^64, one past what 64-bit integers hold: a long double holds every
// integer up to 2^64 exactly (its significand has 64 bits). A long long product overflowed
// (UBSan, found by fuzz_exr: 3404952204 x 3688810038).
long double pixels_of(const Box2i& b) {
    const long long w = static_cast<long long>(b.max.x) - b.min.x + 1;
    const long long h = static_cast<long long>(b.max.y) - b.min.y + 1;
    return w <= 0 || h <= 0 ? 0.0L : static_cast<long double>(w) * static_cast<long double>(h);
}

// A pixel count as an integer.
std::string count_text(long double n) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0Lf", n);
    return text;
}

// The windows fit the scene format's image limit (2^28 pixels, docs/scene-format.md "image"),
// and the file is large enough to hold the pixels claimed at the most their compression can
// expand; every channel sample is at least 2 bytes (half).
void check_part(const PartClaims& part, std::uintmax_t file_bytes, const std::string& path) {
    constexpr long long k_max_pixels = 1LL << 28;
    const auto refuse = [&](const std::string& why) {
        throw Error(ErrorKind::scene, "image \"" + path + "\": cannot be read (" + why + ")");
    };
    // Both windows are required attributes ("OpenEXR File Layout", Header). OpenEXR does not
    // refuse a header without one: it keeps its default 64 x 64 window in its place, so a
    // 484-byte file of a data window of 8 x 16,646,145 pixels and no display window passed the
    // checks below unchecked, and cost 5.2 GB and 11 s (found by fuzz_exr).
    if (!part.has_data || !part.has_display)
        refuse(std::string("the header has no ") +
               (part.has_data ? "displayWindow" : "dataWindow"));
    // The compression is required too, and missing it OpenEXR assumes ZIP while the size check
    // below had no method to bound the data window by: a 375-byte file with a 7,077,896 x 6
    // data window and no compression cost 841 MB and 4.9 s, more than 20 s under ASan (found by
    // fuzz_exr).
    if (part.compression < 0) refuse("the header has no compression");
    const long double display = pixels_of(part.display), data = pixels_of(part.data);
    if (display == 0 || data == 0) refuse("empty display or data window");
    if (display > k_max_pixels || data > k_max_pixels)
        refuse("a window of " + count_text(std::max(display, data)) +
               " pixels; glint reads at most " + std::to_string(k_max_pixels));
    const double ratio = max_expansion(static_cast<Imf::Compression>(part.compression));
    const double needed = static_cast<double>(data) * static_cast<double>(part.channels) * 2.0;
    if (needed > static_cast<double>(file_bytes) * ratio)
        refuse("the header claims " + count_text(data) + " pixels of " +
               std::to_string(part.channels) + " channels, more than " +
               std::to_string(file_bytes) + " bytes can hold");
}

// Before OpenEXR opens the file. OpenEXR allocates an attribute's value at the size its header
// states, and its line buffers and glint's at the size of the windows, before reading pixels:
// a file of a few KB whose header claimed a 1.9 GB string, or a window of 1e8 pixels, made
// every reader of it (glint diff, merge, --resume) allocate that much (found by fuzz_exr). So
// walk the header as the OpenEXR file layout defines it ("OpenEXR File Layout", Header: name\0
// type\0 int32 size, value; an empty name ends a header; a multi-part file's headers end with
// an empty header; a chlist is entries of name\0 and 16 bytes, ending with an empty name),
// refuse a size larger than what is left of the file, and check each part's windows
// (check_part). A layout this walk does not follow is left to OpenEXR, which reports it.
void check_header(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
    if (!in || ec) return;
    char head[8];
    if (!in.read(head, 8) || std::memcmp(head, "\x76\x2f\x31\x01", 4) != 0) return;
    const bool multipart = (static_cast<unsigned char>(head[5]) & 0x10) != 0; // version bit 12
    const auto read_name = [&](std::string& out) {
        out.clear();
        for (char c; in.get(c);) {
            if (c == '\0') return true;
            if (out.size() >= 255) return false; // names are at most 255 bytes (long names)
            out.push_back(c);
        }
        return false;
    };
    std::string name, type;
    for (;;) {
        PartClaims part;
        bool empty = true;
        for (;;) {
            if (!read_name(name)) return;
            if (name.empty()) break; // the end of this header
            empty = false;
            std::int32_t size = 0;
            if (!read_name(type) || !in.read(reinterpret_cast<char*>(&size), 4)) return;
            const auto at = static_cast<std::uintmax_t>(in.tellg());
            const std::uintmax_t left = file_bytes - std::min(at, file_bytes);
            if (size < 0 || static_cast<std::uintmax_t>(size) > left)
                throw Error(ErrorKind::scene,
                            "image \"" + path + "\": cannot be read (attribute \"" + name +
                                "\" claims " + std::to_string(size) + " bytes; the file has " +
                                std::to_string(left) + " left)");
            // A type of fixed size must have that size: OpenEXR reads the type's own size and
            // goes on from there, so a wrong one made it parse the value as further attributes
            // (found by fuzz_exr: a box2i of 528 bytes cost 11.7 s and 1.9 GB).
            if (const int fixed = fixed_size_of(type); fixed >= 0 && size != fixed)
                throw Error(ErrorKind::scene,
                            "image \"" + path + "\": cannot be read (attribute \"" + name +
                                "\" of type " + type + " has " + std::to_string(size) +
                                " bytes, not " + std::to_string(fixed) + ")");
            std::vector<char> value(static_cast<std::size_t>(size));
            if (!in.read(value.data(), size)) return;
            if (type == "box2i" && size == 16 &&
                (name == "dataWindow" || name == "displayWindow")) {
                Box2i& box = name == "dataWindow" ? part.data : part.display;
                std::memcpy(&box.min.x, &value[0], 4); // little-endian, as this machine
                std::memcpy(&box.min.y, &value[4], 4);
                std::memcpy(&box.max.x, &value[8], 4);
                std::memcpy(&box.max.y, &value[12], 4);
                (name == "dataWindow" ? part.has_data : part.has_display) = true;
            } else if (type == "compression" && size == 1) {
                const int method = static_cast<unsigned char>(value[0]);
                // A method OpenEXR does not define would be cast to its enum (UBSan: an invalid
                // enum value; found by fuzz_exr, compression 115), whatever the attribute's name.
                if (method >= Imf::NUM_COMPRESSION_METHODS)
                    throw Error(ErrorKind::scene, "image \"" + path +
                                                      "\": cannot be read (attribute \"" + name +
                                                      "\": compression method " +
                                                      std::to_string(method) + " does not exist)");
                // Only the attribute of this name is the part's compression.
                if (name == "compression") part.compression = method;
            } else if (type == "chlist") {
                std::size_t i = 0;
                for (; i < value.size() && value[i] != '\0'; ++part.channels) {
                    while (i < value.size() && value[i] != '\0') ++i; // the name
                    i += 1 + 16; // its terminator; type, linear, reserved, x and y sampling
                }
                // OpenEXR reads a channel list up to its empty name, whatever its size says, and
                // goes on from there: the two must agree, or it parses the rest differently
                // from this walk (found by fuzz_exr: 16 s for a 456-byte file).
                if (i + 1 != value.size())
                    throw Error(ErrorKind::scene,
                                "image \"" + path + "\": cannot be read (attribute \"" + name +
                                    "\": its channel list does not end at its size, " +
                                    std::to_string(size) + " bytes)");
            }
        }
        if (empty) return; // the empty header ending a multi-part list
        check_part(part, file_bytes, path);
        if (!multipart) return;
    }
}

} // namespace

ExrImage read_exr_file(const std::string& path) {
    check_header(path);
    try {
        Imf::InputFile in(path.c_str());
        const Imf::Header& h = in.header();
        const Box2i display = h.displayWindow(), data = h.dataWindow();
        ExrImage image;
        image.width = display.max.x - display.min.x + 1;
        image.height = display.max.y - display.min.y + 1;
        image.window = Region{data.min.x - display.min.x, data.min.y - display.min.y,
                              data.max.x - display.min.x + 1, data.max.y - display.min.y + 1};
        image.held =
            Region{std::max(image.window.x0, 0), std::max(image.window.y0, 0),
                   std::min(image.window.x1, image.width), std::min(image.window.y1, image.height)};
        if (image.held.empty()) image.held = Region{};
        image.attributes = string_attributes(h);
        // Read the data window into its own buffer, then keep what lies in the display window.
        const int dw = data.max.x - data.min.x + 1, dh = data.max.y - data.min.y + 1;
        std::vector<float> rgb(static_cast<std::size_t>(dw) * dh * 3, 0.0f);
        const bool grey = !h.channels().findChannel("R") && h.channels().findChannel("Y");
        Imf::FrameBuffer fb = grey ? rgb_frame_buffer(rgb.data(), dw, data.min, {"Y"})
                                   : rgb_frame_buffer(rgb.data(), dw, data.min);
        // Coverage and the AOV layers, each into its own buffer of the data window.
        const bool has_alpha = h.channels().findChannel("A") != nullptr;
        std::vector<float> alpha(has_alpha ? static_cast<std::size_t>(dw) * dh : 0, 0.0f);
        if (has_alpha) insert_slices(fb, alpha.data(), 1, dw, data.min, {"A"});
        const auto listed = image.attributes.find(k_layers_attribute);
        const auto names =
            layers_of(h, listed == image.attributes.end() ? nullptr : &listed->second, path);
        std::vector<std::vector<float>> layers;
        for (const auto& channels : names) {
            layers.emplace_back(static_cast<std::size_t>(dw) * dh * channels.size(), 0.0f);
            insert_slices(fb, layers.back().data(), channels.size(), dw, data.min, channels);
        }
        in.setFrameBuffer(fb);
        in.readPixels(data.min.y, data.max.y);
        Film& film = image.film;
        film = Film(image.held.width(), image.held.height());
        if (has_alpha) film.alpha.assign(film.rgb.size() / 3, 0.0f);
        for (const auto& channels : names)
            film.layers.push_back(FilmLayer{
                channels, std::vector<float>(film.rgb.size() / 3 * channels.size(), 0.0f)});
        for (int y = 0; y < film.height; ++y)
            for (int x = 0; x < film.width; ++x) {
                // The same pixel in the data window's buffers.
                const std::size_t i =
                    static_cast<std::size_t>(y + image.held.y0 - image.window.y0) * dw +
                    (x + image.held.x0 - image.window.x0);
                const float* p = &rgb[i * 3];
                film.set_pixel(x, y, grey ? Color(p[0]) : Color(p[0], p[1], p[2]));
                if (has_alpha) film.alpha[film.index(x, y)] = alpha[i];
                for (std::size_t l = 0; l < names.size(); ++l) {
                    const std::size_t n = names[l].size();
                    std::copy_n(&layers[l][i * n], n, film.layers[l].at(film.width, x, y));
                }
            }
        return image;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(read_failure_kind(path),
                    "image \"" + path + "\": cannot be read (" + e.what() + ")");
    }
}

Film display_film(const ExrImage& image) {
    Film out(image.width, image.height);
    const Film& held = image.film;
    if (!held.alpha.empty()) out.alpha.assign(out.rgb.size() / 3, 0.0f);
    for (const FilmLayer& l : held.layers)
        out.layers.push_back(FilmLayer{
            l.channels, std::vector<float>(out.rgb.size() / 3 * l.channels.size(), 0.0f)});
    for (int y = 0; y < held.height; ++y)
        for (int x = 0; x < held.width; ++x) {
            const int fx = x + image.held.x0, fy = y + image.held.y0;
            out.set_pixel(fx, fy, held.pixel(x, y));
            if (!held.alpha.empty()) out.alpha[out.index(fx, fy)] = held.alpha[held.index(x, y)];
            for (std::size_t l = 0; l < held.layers.size(); ++l)
                std::copy_n(held.layers[l].at(held.width, x, y), held.layers[l].channels.size(),
                            out.layers[l].at(out.width, fx, fy));
        }
    return out;
}

std::map<std::string, std::string> read_exr_attributes(const std::string& path) {
    try {
        check_header(path);
        Imf::InputFile in(path.c_str());
        return string_attributes(in.header());
    } catch (const std::exception&) {
        return {};
    }
}

} // namespace glint
