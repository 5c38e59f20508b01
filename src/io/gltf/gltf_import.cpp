// glTF 2.0 import: tinygltf parses the file (JSON, GLB chunks, base64 data URIs, external
// buffers); its errors become glint errors; gltf_walk.h turns the model into a GltfAsset.
#include "glint/io/gltf_import.h"

#include "gltf_draco.h"
#include "gltf_extensions.h"
#include "gltf_walk.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace glint {

namespace {

namespace fs = std::filesystem;

// tinygltf calls this for every image it reads; the encoded bytes are kept as they are (the
// `image` texture decodes them through OpenImageIO), so tinygltf's own decoder never runs.
// For an image in a bufferView, tinygltf 2.7 passes &buffer.data[byteOffset] and byteLength
// without checking them against the buffer (a file could make us read any length of heap), so
// those bytes are not touched here: copy_buffer_view_images takes them after the bufferViews
// have been checked.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    image->as_is = true;
    if (image->bufferView == -1 && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

// The encoded bytes of every bufferView image; check_buffer_views has verified each view lies
// inside its buffer (and tinygltf that the view and buffer indices exist).
void copy_buffer_view_images(tinygltf::Model& model) {
    for (tinygltf::Image& image : model.images) {
        if (image.bufferView < 0 ||
            static_cast<std::size_t>(image.bufferView) >= model.bufferViews.size())
            continue;
        const tinygltf::BufferView& view =
            model.bufferViews[static_cast<std::size_t>(image.bufferView)];
        const std::vector<unsigned char>& data =
            model.buffers.at(static_cast<std::size_t>(view.buffer)).data;
        if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
            continue; // reported by check_buffer_views
        const auto first = data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset);
        image.image.assign(first, first + static_cast<std::ptrdiff_t>(view.byteLength));
    }
}

// File access for tinygltf: no shell-style path expansion (tinygltf's default runs wordexp), and
// every file asked for but missing is remembered, so that a missing buffer is exit 3.
struct FileWatch {
    std::vector<std::string> missing;
    std::vector<std::string> read; // every file tinygltf read: the .gltf, buffers, images
    const StopToken* stop = nullptr;
};

bool file_exists(const std::string& path, void* user) {
    // tinygltf also looks in the current folder; glint resolves against the glTF file only (it is
    // given an absolute path, so its own candidates are absolute).
    if (fs::path(path).is_relative()) return false;
    std::error_code ec;
    const bool exists = fs::is_regular_file(path, ec);
    if (!exists) static_cast<FileWatch*>(user)->missing.push_back(path);
    return exists;
}

std::string keep_path(const std::string& path, void*) {
    return path;
}

bool read_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
               void* user) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (err) *err += "cannot read " + path + "\n";
        return false;
    }
    FileWatch& watch = *static_cast<FileWatch*>(user);
    watch.read.push_back(path);
    // In pieces of 16 MiB, looking at the stop between them (a 180 MB .glb took 1-3 s to read on
    // a loaded machine); a stopped read fails, and import_gltf then throws the stop.
    constexpr std::size_t k_piece = std::size_t{16} << 20;
    out->clear();
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (!ec) out->reserve(static_cast<std::size_t>(size));
    while (in) {
        if (watch.stop && watch.stop->stopped()) return false;
        const std::size_t at = out->size();
        out->resize(at + k_piece);
        in.read(reinterpret_cast<char*>(out->data() + at), static_cast<std::streamsize>(k_piece));
        out->resize(at + static_cast<std::size_t>(in.gcount()));
    }
    return true;
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "the importer writes no files\n";
    return false;
}

// tinygltf's messages end in newlines and sometimes hold several lines.
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
            line.pop_back();
        if (!line.empty()) lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

// README "Limits": JSON nesting. tinygltf converts `extras` and `extensions` recursively, one
// stack frame per level (thousands of nested arrays overflowed the stack); real files nest
// about ten levels.
constexpr int k_max_json_depth = 256;
// README "Limits": JSON elements. tinygltf parses the whole JSON into a DOM (nlohmann::json) in
// one call that cannot be stopped, at about 200 bytes and 0.85 µs per element: a 40 MB .gltf of
// 20 M numbers in `extras` took 17 s and 3.9 GB (`glint check`, /usr/bin/time). Real files hold
// far fewer (a node is about 15 elements, and node paths are limited to 1,000,000 anyway); the
// limit keeps the parse under about 1 GB and a few seconds.
constexpr long long k_max_json_elements = 5'000'000;
constexpr long long k_json_dom_bytes_per_element = 200;

// What `json` asks of a parser: the depth of its deepest array or object, and its elements
// (array elements and object members: each comma and each opening bracket outside strings, an
// upper bound). The scan stops once either passes its limit.
struct JsonShape {
    int depth = 0;
    long long elements = 0;
};

JsonShape json_shape(const char* json, std::size_t size) {
    JsonShape shape;
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0;
         i < size && shape.depth <= k_max_json_depth && shape.elements <= k_max_json_elements;
         ++i) {
        const char c = json[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            shape.depth = std::max(shape.depth, ++depth);
            ++shape.elements;
        } else if (c == ']' || c == '}') {
            --depth;
        } else if (c == ',') {
            ++shape.elements;
        }
    }
    return shape;
}

// The JSON of a .gltf, or the JSON chunk of a .glb (glTF 2.0 §4.4: 12-byte header, then chunk 0
// with its length and type "JSON"); empty when the file is too short to hold one, which tinygltf
// then reports.
std::string json_text(const std::string& path, bool binary) {
    std::ifstream in(path, std::ios::binary);
    if (!binary)
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    unsigned char header[20] = {};
    in.read(reinterpret_cast<char*>(header), sizeof header);
    if (in.gcount() != sizeof header || std::memcmp(header + 16, "JSON", 4) != 0) return {};
    const std::uint32_t length =
        static_cast<std::uint32_t>(header[12]) | static_cast<std::uint32_t>(header[13]) << 8 |
        static_cast<std::uint32_t>(header[14]) << 16 | static_cast<std::uint32_t>(header[15]) << 24;
    std::error_code ec;
    const std::uintmax_t file_size = fs::file_size(path, ec);
    if (ec || length > file_size) return {};
    std::string text(length, '\0');
    in.read(text.data(), static_cast<std::streamsize>(length));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return text;
}

// glTF 2.0 §3.12: a required extension the loader does not support means the asset cannot be
// loaded. Checked first on every path, also when tinygltf failed (it stops, for instance, at
// what a Draco or quantized file holds in place of plain accessors), so that the message names
// the extension.
void check_required_extensions(const tinygltf::Model& model, const std::string& path,
                               Diagnostics& d) {
    for (std::size_t i = 0; i < model.extensionsRequired.size(); ++i)
        if (!gltf::is_supported_extension(model.extensionsRequired[i]))
            d.error({path, 0, 0}, "/extensionsRequired/" + std::to_string(i) + ": extension \"" +
                                      model.extensionsRequired[i] + "\" is not supported");
}

bool has_glb_magic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in.gcount() == 4 && std::string(magic, 4) == "glTF";
}

} // namespace

bool is_gltf_file(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".gltf" || ext == ".glb";
}

GltfAsset import_gltf(const std::string& path, const StopToken* stop) {
    GltfAsset asset;
    asset.file = path;
    const std::string name = fs::path(path).filename().string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw Error(ErrorKind::missing_file, SourceLoc{path, 0, 0}, "glTF file does not exist");

    const bool binary = has_glb_magic(path);
    const std::string json = json_text(path, binary);
    const JsonShape shape = json_shape(json.data(), json.size());
    if (shape.depth > k_max_json_depth)
        throw Error(ErrorKind::scene, SourceLoc{path, 0, 0},
                    "JSON arrays and objects nested deeper than " +
                        std::to_string(k_max_json_depth) +
                        " levels (a limit, see the README's \"Limits\")");
    if (shape.elements > k_max_json_elements)
        throw Error(ErrorKind::scene, SourceLoc{path, 0, 0},
                    "JSON of more than " + std::to_string(k_max_json_elements) +
                        " elements (a limit, see the README's \"Limits\")");
    // --max-memory: the parse's DOM, asked before it is built (validation asked for five times
    // the file already, which a file of many small elements exceeds).
    if (stop) stop->reserve(k_json_dom_bytes_per_element * shape.elements);

    tinygltf::TinyGLTF loader;
    FileWatch watch;
    watch.stop = stop;
    loader.SetFsCallbacks(
        tinygltf::FsCallbacks{&file_exists, &keep_path, &read_file, &refuse_write, &watch});
    loader.SetImageLoader(&keep_encoded_image, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string absolute = fs::absolute(path, ec).string();
    bool ok = false;
    std::vector<gltf::DracoStandIn> draco_patched;
    try {
        ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, absolute)
                    : loader.LoadASCIIFromFile(&model, &err, &warn, absolute);
        // A Draco primitive's indices accessor has no bufferView, at which tinygltf stops: read
        // again from memory with stand-ins (gltf_draco.h).
        if (!ok && json.find("KHR_draco_mesh_compression") != std::string::npos)
            draco_patched = gltf::draco_stand_ins(model);
        std::string patched;
        if (!draco_patched.empty()) patched = gltf::patch_draco_json(json, draco_patched);
        std::vector<unsigned char> glb;
        if (binary && !patched.empty()) glb = gltf::patch_draco_glb(absolute, json, patched);
        if (!patched.empty() && (!binary || !glb.empty())) {
            const std::string base_dir = fs::path(absolute).parent_path().string();
            model = tinygltf::Model();
            err.clear();
            warn.clear();
            ok = binary
                     ? loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(),
                                                   static_cast<unsigned>(glb.size()), base_dir)
                     : loader.LoadASCIIFromString(&model, &err, &warn, patched.data(),
                                                  static_cast<unsigned>(patched.size()), base_dir);
        } else {
            draco_patched.clear();
        }
    } catch (const std::exception& e) {
        // tinygltf reports through `err`; its JSON library may still throw on odd input.
        throw Error(ErrorKind::scene, SourceLoc{path, 0, 0},
                    std::string("not a valid glTF file (tinygltf: ") + e.what() + ")");
    }
    if (stop) stop->check(); // a stopped read made tinygltf fail: the stop, not its message
    Diagnostics d;
    gltf::Importer importer(model, path, d, asset, stop);
    if (!ok) {
        check_required_extensions(model, path, d);
        d.throw_if_any();
        // A buffer file that does not exist: tinygltf stops at the first, model.buffers.size().
        for (const std::string& missing : watch.missing) {
            // (A missing image is only a warning to tinygltf; a buffer stops it with this error.)
            if (err.find("File not found") == std::string::npos) continue;
            const std::string where = "/buffers/" + std::to_string(model.buffers.size()) + "/uri";
            throw Error(ErrorKind::missing_file, SourceLoc{path, 0, 0},
                        where + ": \"" + fs::path(missing).filename().string() +
                            "\" does not exist (looked for " + missing + ")");
        }
        importer.check_structure();
        d.throw_if_any();
        std::vector<Diagnostic> list;
        for (const std::string& line : lines_of(err))
            list.push_back(
                {SourceLoc{path, 0, 0}, "not a valid glTF file (tinygltf: " + line + ")"});
        if (list.empty())
            list.push_back({SourceLoc{path, 0, 0}, "not a valid glTF file (tinygltf failed)"});
        throw Error(ErrorKind::scene, list);
    }
    for (const std::string& line : lines_of(warn))
        // tinygltf reports a missing image only as a warning; the material mapping makes it exit 3.
        if (line.find("external 'uri' for image") == std::string::npos)
            asset.warnings.push_back("tinygltf: " + line);

    // A used extension glint does not read can be ignored (§3.12), with one warning naming it.
    check_required_extensions(model, path, d);
    for (std::size_t i = 0; i < model.extensionsUsed.size(); ++i) {
        const std::string& e = model.extensionsUsed[i];
        const auto first = model.extensionsUsed.begin() + static_cast<std::ptrdiff_t>(i);
        if (!gltf::is_supported_extension(e) &&
            std::find(model.extensionsUsed.begin(), first, e) == first)
            asset.warnings.push_back("extension \"" + e +
                                     "\" is ignored: " + gltf::ignored_extension_effect(e));
    }
    d.throw_if_any();

    importer.check_structure();
    d.throw_if_any();
    gltf::decode_draco_primitives(model, path, draco_patched, d);
    d.throw_if_any();
    copy_buffer_view_images(model);
    importer.run();
    d.throw_if_any();
    for (std::string& w : asset.warnings) w = name + ": " + w;
    for (const std::string& read : watch.read) {
        const std::string canonical = fs::weakly_canonical(read, ec).string();
        if (std::find(asset.files.begin(), asset.files.end(), canonical) == asset.files.end())
            asset.files.push_back(canonical);
    }
    return asset;
}

} // namespace glint