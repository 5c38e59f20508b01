// ColourConfig::chromaticities(): the rendering space's primaries and white point, for the EXR
// `chromaticities` attribute (OpenEXR "Technical Introduction", Standard Attributes), computed
// from the config rather than assumed.
//
// The unit vectors R, G, B and the white R+G+B of the rendering space are converted to CIE XYZ
// through the config's interchange roles (OCIO 2.1: `cie_xyz_d65_interchange` is CIE XYZ with
// D65 white; `aces_interchange` is ACES2065-1, whose AP0 primaries have a closed-form XYZ
// matrix), then to xy = (X, Y) / (X + Y + Z) (CIE 15:2004 §7.3).
//
// A config joins a space to an interchange whose white differs from the space's own through a
// chromatic adaptation (Bradford in OCIO's built-ins), and an adaptation moves the primaries;
// the transforms alone cannot tell the space's native white (the interchange's white comes out
// either way). So each interchange gives a candidate, and the one that matches a standard set of
// primaries (the table below) within 2e-4 in x and y is taken; with no match the D65 candidate
// is taken when the config has that role (most non-ACES scene-linear spaces are D65), else the
// ACES one. A config with neither role gets no chromaticities (docs/colour.md "EXR").
#include "glint/image/colour_config.h"

#include "image/colour_config_impl.h"

#include <cmath>

namespace OCIO = OCIO_NAMESPACE;

namespace glint {

namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

// The normalised primary matrix RGB → XYZ of primaries and white in xy (SMPTE RP 177-1993
// §3.3): P = [x; y; 1 − x − y] per primary, S = P⁻¹·W with W = (xw/yw, 1, zw/yw), NPM = P·diag(S).
Mat3 normalised_primary_matrix(const Chromaticities& c) {
    Mat3 p{};
    for (int i = 0; i < 3; ++i) {
        p[0][i] = c[2 * i];
        p[1][i] = c[2 * i + 1];
        p[2][i] = 1.0 - c[2 * i] - c[2 * i + 1];
    }
    const double w[3] = {c[6] / c[7], 1.0, (1.0 - c[6] - c[7]) / c[7]};
    // P⁻¹·W by Cramer's rule.
    const auto det3 = [](const Mat3& m) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double d = det3(p);
    Mat3 npm{};
    for (int col = 0; col < 3; ++col) {
        Mat3 q = p;
        for (int row = 0; row < 3; ++row) q[row][col] = w[row];
        const double s = det3(q) / d;
        for (int row = 0; row < 3; ++row) npm[row][col] = p[row][col] * s;
    }
    return npm;
}

// SMPTE ST 2065-1:2012 §4.1: ACES AP0 primaries and the ACES white (≈ D60).
constexpr Chromaticities k_ap0 = {0.7347, 0.2653, 0.0, 1.0, 0.0001, -0.0770, 0.32168, 0.33767};

// Standard primaries the native white is recognised by: ITU-R BT.709-6 Table 1 items 1.3/1.4,
// ITU-R BT.2020-2 Table 3, SMPTE EG 432-1 (P3-D65), ACES AP0 (above) and AP1 (Academy S-2014-004
// §4.1).
constexpr Chromaticities k_standards[] = {
    {0.640, 0.330, 0.300, 0.600, 0.150, 0.060, 0.3127, 0.3290},
    {0.708, 0.292, 0.170, 0.797, 0.131, 0.046, 0.3127, 0.3290},
    {0.680, 0.320, 0.265, 0.690, 0.150, 0.060, 0.3127, 0.3290},
    k_ap0,
    {0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767},
};

bool is_standard(const Chromaticities& c) {
    for (const Chromaticities& s : k_standards) {
        bool near = true;
        for (int i = 0; i < 8; ++i) near = near && std::abs(c[i] - s[i]) <= 2e-4;
        if (near) return true;
    }
    return false;
}

// xy of R, G, B and white of `rendering` through `role`; `to_xyz` maps the role's RGB to XYZ.
std::optional<Chromaticities> through(const ColourConfig::Impl& m, const char* role,
                                      const std::optional<Mat3>& to_xyz) {
    if (!m.has_role(role)) return std::nullopt;
    OCIO::ConstCPUProcessorRcPtr processor;
    try {
        processor = m.config->getProcessor(m.rendering.c_str(), role)->getDefaultCPUProcessor();
    } catch (const OCIO::Exception&) {
        return std::nullopt;
    }
    Chromaticities out{};
    const double units[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    for (int k = 0; k < 4; ++k) {
        float rgb[3] = {static_cast<float>(units[k][0]), static_cast<float>(units[k][1]),
                        static_cast<float>(units[k][2])};
        processor->applyRGB(rgb);
        double xyz[3] = {rgb[0], rgb[1], rgb[2]};
        if (to_xyz) {
            for (int row = 0; row < 3; ++row) {
                xyz[row] = 0.0;
                for (int col = 0; col < 3; ++col) xyz[row] += (*to_xyz)[row][col] * rgb[col];
            }
        }
        const double sum = xyz[0] + xyz[1] + xyz[2];
        if (!(std::abs(sum) > 0.0) || !std::isfinite(sum)) return std::nullopt;
        out[2 * k] = xyz[0] / sum;
        out[2 * k + 1] = xyz[1] / sum;
    }
    return out;
}

} // namespace

std::optional<Chromaticities> ColourConfig::chromaticities() const {
    const auto d65 = through(*m, OCIO::ROLE_INTERCHANGE_DISPLAY, std::nullopt);
    const auto aces = through(*m, OCIO::ROLE_INTERCHANGE_SCENE, normalised_primary_matrix(k_ap0));
    if (d65 && is_standard(*d65)) return d65;
    if (aces && is_standard(*aces)) return aces;
    return d65 ? d65 : aces;
}

} // namespace glint
