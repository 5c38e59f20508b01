#pragma once
// libdraco's edgebreaker mesh decoder with bounds checked between its stages, for bitstreams
// glint did not write. libdraco trusts some counts it reads and loops over them without a way
// to stop it: a texture coordinate attribute's orientation count (an int32, Draco bitstream
// specification, "TexCoords Prediction Decoder") of 1.7e9 in a 5.8 KB file cost 10-12 s and
// 210 MB (tests/fuzz/regressions/gltf/draco-slow-11s.glb). The connectivity is decoded first, so
// the mesh's counts are known before any attribute is read; each attribute decoder's data is
// checked against them before libdraco decodes it.
#include <draco/compression/mesh/mesh_edgebreaker_decoder.h>

#include <cstddef>
#include <string>

namespace glint::draco_module {

class BoundedEdgebreakerDecoder : public draco::MeshEdgebreakerDecoder {
  public:
    BoundedEdgebreakerDecoder(std::size_t max_points, std::size_t max_faces)
        : m_max_points(max_points), m_max_faces(max_faces) {}

    // Why the bitstream was refused before libdraco decoded it all, or "" (then a failed decode
    // is libdraco's own answer).
    const std::string& refusal() const { return m_refusal; }

  protected:
    // Called by libdraco after the connectivity and the attribute decoders' headers are read;
    // decodes the attribute decoders in libdraco's order (PointCloudDecoder::DecodeAllAttributes),
    // each after checking what it claims.
    bool DecodeAllAttributes() override;

  private:
    // The refusal of attribute decoder `d` when its data, starting at the buffer's position,
    // claims more than the mesh holds, or "".
    std::string check_decoder(int d);

    std::size_t m_max_points;
    std::size_t m_max_faces;
    std::string m_refusal;
};

} // namespace glint::draco_module
