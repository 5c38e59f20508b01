// The sphere side-car's bytes (glint/scene/sphere_array.h): little-endian binary64, whatever the
// host's byte order.
#include "glint/scene/sphere_array.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace glint {

namespace {

std::uint64_t swap_if_big_endian(std::uint64_t bits) {
    if constexpr (std::endian::native == std::endian::big) {
        std::uint64_t out = 0;
        for (int i = 0; i < 8; ++i) out = (out << 8) | ((bits >> (8 * i)) & 0xFFu);
        return out;
    }
    return bits;
}

} // namespace

std::string write_sphere_sidecar(const std::string& path, const std::vector<double>& values) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot be written";
    std::vector<std::uint64_t> bits(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        bits[i] = swap_if_big_endian(std::bit_cast<std::uint64_t>(values[i]));
    out.write(reinterpret_cast<const char*>(bits.data()),
              static_cast<std::streamsize>(bits.size() * k_sidecar_value_bytes));
    return out ? "" : "cannot be written";
}

std::string read_sphere_sidecar(const std::string& path, std::size_t stride,
                                std::vector<double>& values) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) return "cannot be read";
    const std::streamoff size = in.tellg();
    const std::size_t sphere_bytes = stride * k_sidecar_value_bytes;
    if (size < 0) return "cannot be read";
    if (size == 0 || static_cast<std::size_t>(size) % sphere_bytes != 0)
        return "size " + std::to_string(size) + " bytes is not a whole number of spheres " +
               "(expected a non-zero multiple of " + std::to_string(sphere_bytes) + ": " +
               std::to_string(stride) + " little-endian float64 per sphere)";
    values.resize(static_cast<std::size_t>(size) / k_sidecar_value_bytes);
    in.seekg(0);
    // Straight into the array: the file is never held twice.
    in.read(reinterpret_cast<char*>(values.data()), size);
    if (!in) return "cannot be read";
    if constexpr (std::endian::native == std::endian::big)
        for (double& v : values)
            v = std::bit_cast<double>(swap_if_big_endian(std::bit_cast<std::uint64_t>(v)));
    return "";
}

} // namespace glint
