// glint_draco.so: decodes KHR_draco_mesh_compression buffers with libdraco (see
// draco_module.h for why it is a separately loaded module). Draco dequantizes the attributes it
// quantized (its decoder's default attribute transforms); values are then converted to the
// glTF accessor's component type by Draco's own GeometryAttribute::ConvertValue. Edgebreaker
// bitstreams are decoded by BoundedEdgebreakerDecoder, which checks what the attribute data
// claims before libdraco loops over it (bounded_decoder.h).
#include "draco_module.h"
#include "bounded_decoder.h"

#include <draco/compression/config/compression_shared.h>
#include <draco/compression/decode.h>
#include <draco/compression/point_cloud/point_cloud_decoder.h>
#include <draco/mesh/mesh.h>

#include <cstring>
#include <exception>
#include <memory>
#include <new>

namespace {

using glint::draco_module::AttributeRequest;
using glint::draco_module::DecodedMesh;

// glTF 2.0 §3.6.2.2 component types.
constexpr int k_byte = 5120, k_unsigned_byte = 5121, k_short = 5122, k_unsigned_short = 5123,
              k_unsigned_int = 5125, k_float = 5126;

template <typename T>
bool convert(const draco::PointAttribute& attribute, std::size_t points, int components,
             std::vector<unsigned char>& out) {
    out.resize(points * static_cast<std::size_t>(components) * sizeof(T));
    std::vector<T> value(static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < points; ++i) {
        const draco::AttributeValueIndex index =
            attribute.mapped_index(draco::PointIndex(static_cast<std::uint32_t>(i)));
        if (index.value() >= attribute.size() ||
            !attribute.ConvertValue<T>(index, static_cast<std::int8_t>(components), value.data()))
            return false;
        std::memcpy(out.data() + i * value.size() * sizeof(T), value.data(),
                    value.size() * sizeof(T));
    }
    return true;
}

bool convert(const draco::PointAttribute& attribute, std::size_t points,
             const AttributeRequest& request, std::vector<unsigned char>& out) {
    switch (request.component_type) {
    case k_byte:
        return convert<std::int8_t>(attribute, points, request.components, out);
    case k_unsigned_byte:
        return convert<std::uint8_t>(attribute, points, request.components, out);
    case k_short:
        return convert<std::int16_t>(attribute, points, request.components, out);
    case k_unsigned_short:
        return convert<std::uint16_t>(attribute, points, request.components, out);
    case k_unsigned_int:
        return convert<std::uint32_t>(attribute, points, request.components, out);
    case k_float:
        return convert<float>(attribute, points, request.components, out);
    default:
        return false;
    }
}

std::string decode_mesh(const unsigned char* data, std::size_t size,
                        const std::vector<AttributeRequest>& requests, std::size_t max_points,
                        std::size_t max_faces, DecodedMesh& out) {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(data), size);
    auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
    if (!type.ok())
        return "not a Draco bitstream (draco: " + type.status().error_msg_string() + ")";
    if (type.value() != draco::TRIANGULAR_MESH)
        return "the Draco bitstream holds a point cloud, not a triangle mesh";
    draco::DecoderBuffer header_buffer = buffer; // the header is read again by the decoder
    draco::DracoHeader header;
    const draco::Status read = draco::PointCloudDecoder::DecodeHeader(&header_buffer, &header);
    if (!read.ok()) return "not a Draco bitstream (draco: " + read.error_msg_string() + ")";
    std::unique_ptr<draco::Mesh> mesh;
    if (header.encoder_method == draco::MESH_EDGEBREAKER_ENCODING) {
        // What draco::Decoder::DecodeMeshFromBuffer does for an edgebreaker mesh, with the
        // bounds checked between libdraco's stages.
        glint::draco_module::BoundedEdgebreakerDecoder bounded(max_points, max_faces);
        mesh = std::make_unique<draco::Mesh>();
        const draco::Status status = bounded.Decode(draco::DecoderOptions(), &buffer, mesh.get());
        if (!bounded.refusal().empty()) return bounded.refusal();
        if (!status.ok())
            return "cannot decode the Draco bitstream (draco: " + status.error_msg_string() + ")";
    } else {
        draco::Decoder decoder;
        auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
        if (!decoded.ok())
            return "cannot decode the Draco bitstream (draco: " +
                   decoded.status().error_msg_string() + ")";
        mesh = std::move(decoded).value();
    }
    if (!mesh) return "cannot decode the Draco bitstream (no mesh)";
    const std::size_t points = mesh->num_points();
    const std::size_t faces = mesh->num_faces();
    if (points == 0 || points > max_points)
        return "the Draco mesh has " + std::to_string(points) + " vertices (expected 1 to " +
               std::to_string(max_points) + ")";
    if (faces > max_faces)
        return "the Draco mesh has " + std::to_string(faces) + " triangles (more than " +
               std::to_string(max_faces) + ")";
    out.points = points;
    out.indices.reserve(3 * faces);
    for (std::size_t f = 0; f < faces; ++f) {
        const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(static_cast<std::uint32_t>(f)));
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = face[k].value();
            if (v >= points)
                return "triangle " + std::to_string(f) + " of the Draco mesh names vertex " +
                       std::to_string(v) + " of " + std::to_string(points);
            out.indices.push_back(v);
        }
    }
    out.attributes.resize(requests.size());
    for (std::size_t r = 0; r < requests.size(); ++r) {
        const AttributeRequest& request = requests[r];
        const draco::PointAttribute* attribute =
            mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(request.unique_id));
        if (request.unique_id < 0 || !attribute)
            return "the Draco mesh has no attribute with id " + std::to_string(request.unique_id);
        if (attribute->num_components() != request.components)
            return "Draco attribute " + std::to_string(request.unique_id) + " has " +
                   std::to_string(int(attribute->num_components())) + " components, its accessor " +
                   std::to_string(request.components);
        if (!convert(*attribute, points, request, out.attributes[r]))
            return "Draco attribute " + std::to_string(request.unique_id) +
                   " has values that its accessor's component type cannot hold";
    }
    return {};
}

std::string decode(const unsigned char* data, std::size_t size,
                   const std::vector<AttributeRequest>& requests, std::size_t max_points,
                   std::size_t max_faces, DecodedMesh& out) {
    // Draco reports through its Status; a corrupt size can still make it ask for more memory
    // than there is, which must not cross the module boundary as an exception.
    try {
        return decode_mesh(data, size, requests, max_points, max_faces, out);
    } catch (const std::bad_alloc&) {
        return "cannot decode the Draco bitstream (out of memory)";
    } catch (const std::exception& e) {
        return std::string("cannot decode the Draco bitstream (") + e.what() + ")";
    }
}

const glint::draco_module::Functions k_functions = {glint::draco_module::k_abi_version, &decode};

} // namespace

extern "C" __attribute__((visibility("default"))) const glint::draco_module::Functions*
glint_draco_module() {
    return &k_functions;
}
