#include "gltf_accessor.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace glint::gltf {

namespace {

int component_size(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

std::string type_name(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
        return "VEC2";
    case TINYGLTF_TYPE_VEC3:
        return "VEC3";
    case TINYGLTF_TYPE_VEC4:
        return "VEC4";
    default:
        return "type " + std::to_string(type);
    }
}

std::string component_name(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return "FLOAT";
    default:
        return "componentType " + std::to_string(type);
    }
}

// One component; normalized integers map to [0, 1] or [−1, 1] as in glTF 2.0 §3.11
// (f = max(c / (2^(b−1) − 1), −1) signed, f = c / (2^b − 1) unsigned).
double read_component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    default: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

// Whether [offset, offset + length) lies inside bufferView `view`; reports otherwise.
const unsigned char* view_range(const tinygltf::Model& model, int view, std::size_t offset,
                                std::size_t length, const std::string& where,
                                const std::string& file, Diagnostics& d) {
    if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size()) {
        d.error({file, 0, 0}, where + ": bufferView " + std::to_string(view) +
                                  " does not exist (the file has " +
                                  std::to_string(model.bufferViews.size()) + ")");
        return nullptr;
    }
    const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(view)];
    if (offset > bv.byteLength || length > bv.byteLength - offset) {
        d.error({file, 0, 0}, where + ": needs bytes [" + std::to_string(offset) + ", " +
                                  std::to_string(offset + length) + ") of bufferView " +
                                  std::to_string(view) + ", which has " +
                                  std::to_string(bv.byteLength) + " bytes");
        return nullptr;
    }
    // check_buffer_views has verified the view against its buffer.
    const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(bv.buffer)];
    return buffer.data.data() + bv.byteOffset + offset;
}

} // namespace

int type_components(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    case TINYGLTF_TYPE_MAT4:
        return 16;
    default:
        return 0;
    }
}

bool check_buffer_views(const tinygltf::Model& model, const std::string& file, Diagnostics& d) {
    bool ok = true;
    for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
        const tinygltf::BufferView& bv = model.bufferViews[i];
        const std::string where = "/bufferViews/" + std::to_string(i);
        if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size()) {
            d.error({file, 0, 0}, where + "/buffer: buffer " + std::to_string(bv.buffer) +
                                      " does not exist (the file has " +
                                      std::to_string(model.buffers.size()) + ")");
            ok = false;
            continue;
        }
        const std::size_t size = model.buffers[static_cast<std::size_t>(bv.buffer)].data.size();
        if (bv.byteOffset > size || bv.byteLength > size - bv.byteOffset) {
            d.error({file, 0, 0}, where + ": bytes [" + std::to_string(bv.byteOffset) + ", " +
                                      std::to_string(bv.byteOffset + bv.byteLength) +
                                      ") lie outside buffer " + std::to_string(bv.buffer) +
                                      ", which has " + std::to_string(size) + " bytes");
            ok = false;
        }
    }
    return ok;
}

std::vector<double> read_accessor(const tinygltf::Model& model, const AccessorRequest& request,
                                  const std::string& file, Diagnostics& d, int* components_out) {
    const int index = request.accessor;
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        d.error({file, 0, 0}, request.where + ": accessor " + std::to_string(index) +
                                  " does not exist (the file has " +
                                  std::to_string(model.accessors.size()) + ")");
        return {};
    }
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    const std::string path = "/accessors/" + std::to_string(index);
    if (std::find(request.types.begin(), request.types.end(), a.type) == request.types.end()) {
        std::string expected;
        for (int t : request.types) expected += (expected.empty() ? "" : " or ") + type_name(t);
        d.error({file, 0, 0}, request.where + ": accessor " + std::to_string(index) + " is " +
                                  type_name(a.type) + " (expected " + expected + ")");
        return {};
    }
    if (std::find(request.component_types.begin(), request.component_types.end(),
                  a.componentType) == request.component_types.end()) {
        std::string expected;
        for (int t : request.component_types)
            expected += (expected.empty() ? "" : ", ") + component_name(t);
        d.error({file, 0, 0}, request.where + ": accessor " + std::to_string(index) + " has " +
                                  component_name(a.componentType) +
                                  " components (expected one of: " + expected + ")");
        return {};
    }
    const int n = type_components(a.type);
    const int csize = component_size(a.componentType);
    const std::size_t element = static_cast<std::size_t>(n) * static_cast<std::size_t>(csize);
    if (components_out) *components_out = n;
    // 2^26 elements is far beyond any mesh a Whitted tracer should hold; it also keeps the
    // byte arithmetic below free of overflow.
    if (a.count == 0 || a.count > (std::size_t(1) << 26)) {
        d.error({file, 0, 0}, path + "/count: " + std::to_string(a.count) +
                                  " is out of range (expected 1 to 67108864)");
        return {};
    }
    std::vector<double> values(a.count * static_cast<std::size_t>(n), 0.0);

    // Without a bufferView the accessor is zeros until sparse values replace some (§3.6.2.3).
    if (a.bufferView >= 0) {
        std::size_t stride = element;
        if (static_cast<std::size_t>(a.bufferView) < model.bufferViews.size()) {
            const std::size_t declared =
                model.bufferViews[static_cast<std::size_t>(a.bufferView)].byteStride;
            if (declared != 0) {
                if (declared < element) {
                    d.error({file, 0, 0}, "/bufferViews/" + std::to_string(a.bufferView) +
                                              "/byteStride: " + std::to_string(declared) +
                                              " is smaller than an element of accessor " +
                                              std::to_string(index) + " (" +
                                              std::to_string(element) + " bytes)");
                    return {};
                }
                stride = declared;
            }
        }
        const std::size_t span = stride * (a.count - 1) + element;
        const unsigned char* base =
            view_range(model, a.bufferView, a.byteOffset, span, path, file, d);
        if (!base) return {};
        for (std::size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < n; ++c)
                values[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
                    read_component(base + i * stride + static_cast<std::size_t>(c * csize),
                                   a.componentType, a.normalized);
    }

    if (a.sparse.isSparse) {
        const std::string sparse = path + "/sparse";
        const std::size_t count = static_cast<std::size_t>(std::max(a.sparse.count, 0));
        if (a.sparse.count < 1 || count > a.count) {
            d.error({file, 0, 0}, sparse + "/count: " + std::to_string(a.sparse.count) +
                                      " is out of range (expected 1 to the accessor's count, " +
                                      std::to_string(a.count) + ")");
            return {};
        }
        const int itype = a.sparse.indices.componentType;
        const int isize = itype == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                          : itype == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                          : itype == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                            : 0;
        if (isize == 0) {
            d.error({file, 0, 0}, sparse + "/indices/componentType: " + component_name(itype) +
                                      " (expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT)");
            return {};
        }
        const unsigned char* indices =
            view_range(model, a.sparse.indices.bufferView,
                       static_cast<std::size_t>(std::max(a.sparse.indices.byteOffset, 0)),
                       count * static_cast<std::size_t>(isize), sparse + "/indices", file, d);
        const unsigned char* sparse_values =
            view_range(model, a.sparse.values.bufferView,
                       static_cast<std::size_t>(std::max(a.sparse.values.byteOffset, 0)),
                       count * element, sparse + "/values", file, d);
        if (!indices || !sparse_values) return {};
        for (std::size_t k = 0; k < count; ++k) {
            const double target =
                read_component(indices + k * static_cast<std::size_t>(isize), itype, false);
            if (target >= static_cast<double>(a.count)) {
                d.error({file, 0, 0}, sparse + "/indices: index " +
                                          std::to_string(static_cast<unsigned long long>(target)) +
                                          " at element " + std::to_string(k) +
                                          " is out of range (the accessor has " +
                                          std::to_string(a.count) + " elements)");
                return {};
            }
            const std::size_t i = static_cast<std::size_t>(target);
            for (int c = 0; c < n; ++c)
                values[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
                    read_component(sparse_values + k * element +
                                       static_cast<std::size_t>(c * csize),
                                   a.componentType, a.normalized);
        }
    }
    return values;
}

} // namespace glint::gltf
