#include "bounded_decoder.h"

#include <draco/compression/attributes/attributes_decoder_interface.h>
#include <draco/compression/config/compression_shared.h>
#include <draco/compression/entropy/symbol_decoding.h>
#include <draco/core/varint_decoding.h>
#include <draco/mesh/mesh.h>
#include <draco/mesh/mesh_attribute_corner_table.h>

#include <cstdint>
#include <vector>

namespace glint::draco_module {

bool BoundedEdgebreakerDecoder::DecodeAllAttributes() {
    const std::size_t points = point_cloud()->num_points();
    const std::size_t faces = mesh()->num_faces();
    if (points == 0 || points > m_max_points) {
        m_refusal = "the Draco mesh has " + std::to_string(points) + " vertices (expected 1 to " +
                    std::to_string(m_max_points) + ")";
        return false;
    }
    if (faces > m_max_faces) {
        m_refusal = "the Draco mesh has " + std::to_string(faces) + " triangles (more than " +
                    std::to_string(m_max_faces) + ")";
        return false;
    }
    for (int d = 0; d < num_attributes_decoders(); ++d) {
        m_refusal = check_decoder(d);
        if (!m_refusal.empty()) return false;
        // libdraco hands out its decoders const only; decoding them is what it does itself here.
        auto* decoder = const_cast<draco::AttributesDecoderInterface*>(attributes_decoder(d));
        if (!decoder || !decoder->DecodeAttributes(buffer())) return false;
    }
    return true;
}

std::string BoundedEdgebreakerDecoder::check_decoder(int d) {
    // The layout of an attribute's data (Draco bitstream specification, "Sequential Integer
    // Attribute Decoder" and "Rans Decoding", bitstream 2.x): prediction scheme (I8), transform
    // (I8), compressed (UI8), the entropy-coded values, then the prediction scheme's own data.
    // For the texture coordinate schemes that starts with an orientation count, followed by one
    // orientation bit per count: I32 for MESH_PREDICTION_TEX_COORDS_PORTABLE; for the deprecated
    // MESH_PREDICTION_TEX_COORDS_DEPRECATED (still decoded by libdraco 1.5.5) UI32 before
    // bitstream 2.2 and varUI32 from 2.2 (measured: a count of 2^32-1 cost 33 s). The predictor
    // takes at most one orientation per value it predicts ("ComputeOriginalValues", one per
    // entry), so a legit count is at most the number of values; libdraco bounds the constrained
    // multi-parallelogram's crease flags by the corner count the same way, but not these.
    // Only the first attribute of a decoder is reached without decoding the ones before it, and
    // the number of values is known here only for an attribute with connectivity of its own
    // (seams, as UVs have): then it is its corner table's vertex count (measured on 91
    // edgebreaker files from draco_encoder -cl 1..10: the legit counts are that minus 2). Other
    // layouts are left to libdraco unchecked.
    const draco::AttributesDecoderInterface* decoder = attributes_decoder(d);
    if (!decoder || decoder->GetNumAttributes() < 1 ||
        bitstream_version() < DRACO_BITSTREAM_VERSION(2, 0))
        return {};
    const int id = decoder->GetAttributeId(0);
    const draco::PointAttribute* attribute = point_cloud()->attribute(id);
    const draco::MeshAttributeCornerTable* table = GetAttributeCornerTable(id);
    if (!attribute || !table) return {};
    draco::DecoderBuffer in = *buffer(); // a copy: libdraco reads the data again from the start
    std::int8_t scheme = 0, transform = 0;
    std::uint8_t compressed = 0;
    if (!in.Decode(&scheme) ||
        (scheme != draco::MESH_PREDICTION_TEX_COORDS_PORTABLE &&
         scheme != draco::MESH_PREDICTION_TEX_COORDS_DEPRECATED) ||
        !in.Decode(&transform) || !in.Decode(&compressed))
        return {};
    const std::size_t entries = static_cast<std::size_t>(table->num_vertices());
    const std::size_t values = entries * static_cast<std::size_t>(attribute->num_components());
    if (compressed) {
        std::vector<std::uint32_t> symbols(values);
        if (!draco::DecodeSymbols(static_cast<std::uint32_t>(values), attribute->num_components(),
                                  &in, symbols.data()))
            return {}; // libdraco's decode fails at the same place
    } else {
        std::uint8_t bytes = 0;
        if (!in.Decode(&bytes) || bytes == 0 || bytes > 4) return {};
        in.Advance(static_cast<std::int64_t>(values * bytes));
    }
    std::uint64_t orientations = 0;
    if (scheme == draco::MESH_PREDICTION_TEX_COORDS_PORTABLE) {
        std::int32_t count = 0;
        if (!in.Decode(&count) || count < 0) return {};
        orientations = static_cast<std::uint64_t>(count);
    } else {
        std::uint32_t count = 0;
        if (bitstream_version() < DRACO_BITSTREAM_VERSION(2, 2) ? !in.Decode(&count)
                                                                : !draco::DecodeVarint(&count, &in))
            return {};
        orientations = count;
    }
    if (orientations <= entries) return {};
    return "Draco attribute " + std::to_string(attribute->unique_id()) + " (texture coordinates) " +
           "claims " + std::to_string(orientations) + " predicted orientations (expected at most " +
           std::to_string(entries) + ", one per value)";
}

} // namespace glint::draco_module
