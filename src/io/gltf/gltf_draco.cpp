#include "gltf_draco.h"
#include "gltf_accessor.h"

#include "glint/core/install_paths.h"
#include "io/gltf/draco/draco_module.h"

#include <algorithm>
#include <cstring>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>

namespace glint::gltf {

namespace {

constexpr const char* k_draco = "KHR_draco_mesh_compression";

// The limits of read_accessor (2^26 elements) for the decoded vertices and triangles.
constexpr std::size_t k_max_elements = std::size_t(1) << 26;

// glint_draco.so sits in glint/ beside libglint_core.so, like glint_oiio.so
// (src/image/oiio_loader.cpp), in the build tree and when installed.
const draco_module::Functions* load_module(const std::string& path, std::string& error) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        error = "cannot load the Draco decoder module \"" + path + "\" (" + ::dlerror() +
                "); glint was built without libdraco, or the module or libdraco is not "
                "installed";
        return nullptr;
    }
    using Entry = const draco_module::Functions* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, "glint_draco_module"));
    const draco_module::Functions* f = entry ? entry() : nullptr;
    if (!f || f->abi_version != draco_module::k_abi_version) {
        error = "Draco decoder module \"" + path + "\" is from another glint build";
        return nullptr;
    }
    return f; // never unloaded: the answer is remembered for the process
}

const draco_module::Functions* module(std::string& error) {
    static std::once_flag once;
    static const draco_module::Functions* functions = nullptr;
    static std::string load_error;
    std::call_once(once, [] {
        functions = load_module(
            (std::filesystem::path(glint_library_dir()) / "glint_draco.so").string(), load_error);
    });
    error = load_error;
    return functions;
}

bool needs_decoding(const tinygltf::Model& model, const tinygltf::Primitive& p,
                    const tinygltf::Value& attributes, const std::vector<DracoStandIn>& patched) {
    if (std::find_if(patched.begin(), patched.end(), [&](const DracoStandIn& s) {
            return s.accessor == p.indices;
        }) != patched.end())
        return true;
    if (std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), k_draco) !=
        model.extensionsRequired.end())
        return true;
    // Used only: the accessors hold uncompressed fallback data (the README, "Conformance"),
    // which is read as it is, without loading the decoder; an accessor without data needs it.
    for (const std::string& name : attributes.Keys()) {
        auto it = p.attributes.find(name);
        if (it == p.attributes.end() || it->second < 0 ||
            static_cast<std::size_t>(it->second) >= model.accessors.size())
            continue;
        const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(it->second)];
        if (a.bufferView < 0 && !a.sparse.isSparse) return true;
    }
    return false;
}

// A new buffer view over `bytes`, appended to buffer `buffer` (4-byte aligned, §3.6.2.4).
int add_view(tinygltf::Model& model, int buffer, const std::vector<unsigned char>& bytes) {
    std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(buffer)].data;
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = buffer;
    view.byteOffset = data.size();
    view.byteLength = bytes.size();
    data.insert(data.end(), bytes.begin(), bytes.end());
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
}

// The accessor now reads the decoded values (tightly packed, from the view's start).
void point_at(tinygltf::Accessor& a, int view) {
    a.bufferView = view;
    a.byteOffset = 0;
    a.sparse = {};
    a.sparse.isSparse = false;
}

void decode_primitive(tinygltf::Model& model, std::size_t m, std::size_t pi,
                      const std::string& file, const std::vector<DracoStandIn>& patched,
                      Diagnostics& d) {
    const std::string where = "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(pi) +
                              "/extensions/" + k_draco;
    const SourceLoc loc{file, 0, 0};
    const std::size_t start = d.list().size();
    const tinygltf::Primitive& p = model.meshes[m].primitives[pi];
    const tinygltf::Value& ext = p.extensions.at(k_draco);
    if (!ext.IsObject() || !ext.Has("bufferView") || !ext.Get("bufferView").IsInt()) {
        d.error(loc, where + "/bufferView: missing or not an integer (expected a bufferView "
                             "index)");
        return;
    }
    if (!ext.Has("attributes") || !ext.Get("attributes").IsObject()) {
        d.error(loc, where + "/attributes: missing or not an object");
        return;
    }
    const tinygltf::Value& attributes = ext.Get("attributes");
    if (!needs_decoding(model, p, attributes, patched)) return;
    const int view_index = ext.Get("bufferView").GetNumberAsInt();
    if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size()) {
        d.error(loc, where + "/bufferView: bufferView " + std::to_string(view_index) +
                         " does not exist (the file has " +
                         std::to_string(model.bufferViews.size()) + ")");
        return;
    }
    // The README ("Conformance"): the compressed data is triangles (or strips, which Draco
    // decodes into triangles; glint reads it as the triangle list it is).
    if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES) {
        d.error(loc, "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(pi) +
                         "/mode: " + std::to_string(p.mode) +
                         " with Draco compression (glint decodes triangles, mode 4)");
        return;
    }
    if (p.indices < 0 || static_cast<std::size_t>(p.indices) >= model.accessors.size()) {
        d.error(loc, "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(pi) +
                         "/indices: a Draco-compressed primitive needs an indices accessor");
        return;
    }
    std::vector<draco_module::AttributeRequest> requests;
    std::vector<int> accessors;
    for (const std::string& name : attributes.Keys()) {
        const tinygltf::Value& id = attributes.Get(name);
        auto it = p.attributes.find(name);
        if (!id.IsInt()) {
            d.error(loc, where + "/attributes/" + name +
                             ": not an integer (expected a Draco "
                             "attribute id)");
            continue;
        }
        if (it == p.attributes.end()) {
            d.error(loc, where + "/attributes/" + name +
                             ": the primitive has no accessor for this attribute");
            continue;
        }
        if (it->second < 0 || static_cast<std::size_t>(it->second) >= model.accessors.size()) {
            d.error(loc, "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(pi) +
                             "/attributes/" + name + ": accessor " + std::to_string(it->second) +
                             " does not exist (the file has " +
                             std::to_string(model.accessors.size()) + ")");
            continue;
        }
        const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(it->second)];
        requests.push_back({id.GetNumberAsInt(), a.componentType, type_components(a.type)});
        accessors.push_back(it->second);
    }
    if (d.list().size() != start) return;
    std::string error;
    const draco_module::Functions* draco = module(error);
    if (!draco) {
        d.error(loc, where + ": " + error);
        return;
    }
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
    // check_buffer_views has verified the view lies inside its buffer.
    const unsigned char* bytes =
        model.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset;
    draco_module::DecodedMesh mesh;
    error = draco->decode(bytes, view.byteLength, requests, k_max_elements, k_max_elements, mesh);
    if (!error.empty()) {
        d.error(loc, where + ": bufferView " + std::to_string(view_index) + ": " + error);
        return;
    }
    // Every accessor's count is the decoded mesh's (the README, "Conformance").
    const std::size_t before = d.list().size();
    for (int a : accessors)
        if (model.accessors[static_cast<std::size_t>(a)].count != mesh.points)
            d.error(loc, "/accessors/" + std::to_string(a) + "/count: " +
                             std::to_string(model.accessors[static_cast<std::size_t>(a)].count) +
                             ", but the Draco mesh of " + where + " has " +
                             std::to_string(mesh.points) + " vertices");
    tinygltf::Accessor& indices = model.accessors[static_cast<std::size_t>(p.indices)];
    if (indices.count != mesh.indices.size())
        d.error(loc, "/accessors/" + std::to_string(p.indices) +
                         "/count: " + std::to_string(indices.count) + ", but the Draco mesh of " +
                         where + " has " + std::to_string(mesh.indices.size()) + " indices");
    const int index_size = indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                           : indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                           : indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                             : 0;
    if (index_size == 0)
        d.error(loc, "/accessors/" + std::to_string(p.indices) +
                         "/componentType: indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or "
                         "UNSIGNED_INT");
    else if (index_size < 4 && mesh.points > (std::size_t(1) << (8 * index_size)))
        d.error(loc, "/accessors/" + std::to_string(p.indices) + ": the Draco mesh of " + where +
                         " has " + std::to_string(mesh.points) +
                         " vertices, more than its component type can index");
    if (d.list().size() != before) return;

    // The decoded data goes into a buffer of its own, one view per accessor.
    model.buffers.emplace_back();
    const int buffer = static_cast<int>(model.buffers.size()) - 1;
    for (std::size_t r = 0; r < accessors.size(); ++r)
        point_at(model.accessors[static_cast<std::size_t>(accessors[r])],
                 add_view(model, buffer, mesh.attributes[r]));
    std::vector<unsigned char> packed(mesh.indices.size() * static_cast<std::size_t>(index_size));
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const std::uint32_t v = mesh.indices[i];
        // Little-endian, as glTF's buffers (§3.6.1.1).
        for (int b = 0; b < index_size; ++b)
            packed[i * static_cast<std::size_t>(index_size) + static_cast<std::size_t>(b)] =
                static_cast<unsigned char>(v >> (8 * b));
    }
    point_at(model.accessors[static_cast<std::size_t>(p.indices)], add_view(model, buffer, packed));
}

} // namespace

void decode_draco_primitives(tinygltf::Model& model, const std::string& file,
                             const std::vector<DracoStandIn>& patched, Diagnostics& d) {
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
        for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p)
            if (model.meshes[m].primitives[p].extensions.count(k_draco))
                decode_primitive(model, m, p, file, patched, d);
}

std::string draco_module_error(const std::string& path) {
    std::string error;
    load_module(path, error);
    return error;
}

std::vector<DracoStandIn> draco_stand_ins(const tinygltf::Model& partial) {
    std::vector<DracoStandIn> out;
    for (const tinygltf::Mesh& mesh : partial.meshes)
        for (const tinygltf::Primitive& p : mesh.primitives) {
            auto ext = p.extensions.find(k_draco);
            if (ext == p.extensions.end() || !ext->second.Has("bufferView") ||
                !ext->second.Get("bufferView").IsInt() || p.indices < 0 ||
                static_cast<std::size_t>(p.indices) >= partial.accessors.size() ||
                partial.accessors[static_cast<std::size_t>(p.indices)].bufferView >= 0)
                continue;
            const DracoStandIn s{p.indices, ext->second.Get("bufferView").GetNumberAsInt()};
            if (std::find_if(out.begin(), out.end(), [&](const DracoStandIn& o) {
                    return o.accessor == s.accessor;
                }) == out.end())
                out.push_back(s);
        }
    return out;
}

namespace {

// A minimal scan of JSON text (RFC 8259): only as much as finding the elements of one
// top-level array needs. Each returns the offset after what it skipped, or npos.
constexpr std::size_t npos = std::string::npos;

std::size_t skip_ws(const std::string& t, std::size_t i) {
    while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) ++i;
    return i;
}

std::size_t skip_string(const std::string& t, std::size_t i) {
    for (++i; i < t.size(); ++i) {
        if (t[i] == '\\')
            ++i;
        else if (t[i] == '"')
            return i + 1;
    }
    return npos;
}

std::size_t skip_value(const std::string& t, std::size_t i) {
    if (i >= t.size()) return npos;
    if (t[i] == '"') return skip_string(t, i);
    if (t[i] == '{' || t[i] == '[') {
        int depth = 0;
        while (i < t.size()) {
            if (t[i] == '"') {
                i = skip_string(t, i);
                if (i == npos) return npos;
                continue;
            }
            if (t[i] == '{' || t[i] == '[') ++depth;
            if (t[i] == '}' || t[i] == ']')
                if (--depth == 0) return i + 1;
            ++i;
        }
        return npos;
    }
    while (i < t.size() && t[i] != ',' && t[i] != '}' && t[i] != ']' && t[i] != ' ' &&
           t[i] != '\t' && t[i] != '\n' && t[i] != '\r')
        ++i;
    return i;
}

// The offset of the '{' of element `k` of the top-level member `key`'s array, or npos.
std::size_t array_element(const std::string& t, const std::string& key, std::size_t k) {
    std::size_t i = skip_ws(t, 0);
    if (i >= t.size() || t[i] != '{') return npos;
    i = skip_ws(t, i + 1);
    while (i < t.size() && t[i] == '"') {
        const std::size_t end = skip_string(t, i);
        if (end == npos) return npos;
        const bool match = t.compare(i + 1, end - i - 2, key) == 0 && end - i - 2 == key.size();
        i = skip_ws(t, end);
        if (i >= t.size() || t[i] != ':') return npos;
        i = skip_ws(t, i + 1);
        if (match) {
            if (i >= t.size() || t[i] != '[') return npos;
            i = skip_ws(t, i + 1);
            for (std::size_t e = 0;; ++e) {
                if (i >= t.size()) return npos;
                if (e == k) return t[i] == '{' ? i : npos;
                i = skip_ws(t, skip_value(t, i));
                if (i >= t.size() || t[i] != ',') return npos;
                i = skip_ws(t, i + 1);
            }
        }
        i = skip_ws(t, skip_value(t, i));
        if (i >= t.size() || t[i] != ',') return npos;
        i = skip_ws(t, i + 1);
    }
    return npos;
}

} // namespace

std::string patch_draco_json(const std::string& json, const std::vector<DracoStandIn>& stand_ins) {
    std::vector<std::pair<std::size_t, int>> inserts; // (offset of '{', bufferView)
    for (const DracoStandIn& s : stand_ins) {
        const std::size_t at =
            array_element(json, "accessors", static_cast<std::size_t>(s.accessor));
        if (at == npos) return {};
        inserts.emplace_back(at, s.buffer_view);
    }
    std::sort(inserts.rbegin(), inserts.rend()); // from the end, so offsets stay valid
    std::string out = json;
    for (const auto& [at, view] : inserts) {
        const bool empty = out[skip_ws(out, at + 1)] == '}';
        out.insert(at + 1, "\"bufferView\":" + std::to_string(view) + (empty ? "" : ","));
    }
    return out;
}

std::vector<unsigned char> patch_draco_glb(const std::string& path, const std::string& json,
                                           std::string text) {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    // §4.4: header (magic, version, length), then chunk 0 (length, "JSON", data), then the rest.
    const std::size_t old_length = json.size();
    if (file.size() < 20 + old_length) return {};
    while (text.size() % 4) text.push_back(' '); // chunks are 4-byte aligned, padded by spaces
    std::vector<unsigned char> out(file.begin(), file.begin() + 12);
    const auto put32 = [&](std::size_t at, std::size_t v) {
        for (int b = 0; b < 4; ++b)
            out[at + static_cast<std::size_t>(b)] = static_cast<unsigned char>(v >> (8 * b));
    };
    const std::size_t rest = file.size() - 20 - old_length;
    out.resize(20);
    put32(8, 20 + text.size() + rest);
    put32(12, text.size());
    std::memcpy(out.data() + 16, "JSON", 4);
    out.insert(out.end(), text.begin(), text.end());
    out.insert(out.end(), file.begin() + static_cast<std::ptrdiff_t>(20 + old_length), file.end());
    return out;
}

} // namespace glint::gltf
