// The shared machinery of pattern textures (glint/render/pattern.h). Formulas measured against
// POV-Ray 3.7.0.10 by rendering `gradient x` with a [0 rgb 0] [1 rgb 1] map on a plane, 400
// samples over x in [-1, 3], 16-bit linear output (docs/povray-compat.md "Patterns"):
//   ramp      v                    triangle  v < 0.5 ? 2v : 2 - 2v
//   sine      0.5 + 0.5·sin(2πv)   scallop   |sin(πv)|
//   cubic     3v² - 2v³            poly e    v^e
// frequency and phase act before the wave (triangle_wave phase 0.3 at x = 0.005 gives
// 0.61 = triangle(0.305), at 0.305 gives 0.79), and
// fmod's negative results wrap into [0, 1) (frequency -1 at x = 0.005 gives 0.995). Without
// frequency and phase a raw value outside [0, 1] wraps the same way (wood's r = 2.3 renders as
// 0.3, measured at 200 points for gradient, marble, wood, radial, spiral1 and spiral2).
#include "glint/render/pattern.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace glint {

namespace {

// Ken Perlin's reference permutation ("Improving Noise", SIGGRAPH 2002, and its Java reference
// implementation published with the paper), repeated once so that p[i + 1] needs no wrap.
constexpr std::array<int, 256> k_perm = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103,
    30,  69,  142, 8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,
    197, 62,  94,  252, 219, 203, 117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174,
    20,  125, 136, 171, 168, 68,  175, 74,  165, 71,  134, 139, 48,  27,  166, 77,  146, 158, 231,
    83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,  55,  46,  245, 40,  244, 102, 143,
    54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187, 208, 89,  18,  169, 200, 196,
    135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250, 124,
    123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,
    182, 189, 28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101,
    155, 167, 43,  172, 9,   129, 22,  39,  253, 19,  98,  108, 110, 79,  113, 224, 232, 178, 185,
    112, 104, 218, 246, 97,  228, 251, 34,  242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,
    51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,  181, 199, 106, 157, 184, 84,  204, 176,
    115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,  222, 114, 67,  29,  24,  72,  243,
    141, 128, 195, 78,  66,  215, 61,  156, 180};

int perm(int i) {
    return k_perm[static_cast<std::size_t>(i & 255)];
}

double fade(double t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); // 6t^5 - 15t^4 + 10t^3 (Perlin 2002)
}

double lerp(double t, double a, double b) {
    return a + t * (b - a);
}

// The dot product with one of the 12 cube-edge gradients (Perlin 2002, §"gradients").
double grad(int hash, double x, double y, double z) {
    const int h = hash & 15;
    const double u = h < 8 ? x : y;
    const double v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
    return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

// Perlin's improved noise in [-1, 1] (theoretically within about ±1.04 in 3D; clamped by the
// callers that need a range).
double improved_noise(double x, double y, double z) {
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    // The lattice repeats every 256 cells; the cell index is taken modulo 256 in perm().
    const int X = static_cast<int>(std::fmod(fx, 256.0) + (fx < 0 ? 256.0 : 0.0));
    const int Y = static_cast<int>(std::fmod(fy, 256.0) + (fy < 0 ? 256.0 : 0.0));
    const int Z = static_cast<int>(std::fmod(fz, 256.0) + (fz < 0 ? 256.0 : 0.0));
    x -= fx;
    y -= fy;
    z -= fz;
    const double u = fade(x), v = fade(y), w = fade(z);
    const int A = perm(X) + Y, AA = perm(A) + Z, AB = perm(A + 1) + Z;
    const int B = perm(X + 1) + Y, BA = perm(B) + Z, BB = perm(B + 1) + Z;
    return lerp(w,
                lerp(v, lerp(u, grad(perm(AA), x, y, z), grad(perm(BA), x - 1, y, z)),
                     lerp(u, grad(perm(AB), x, y - 1, z), grad(perm(BB), x - 1, y - 1, z))),
                lerp(v,
                     lerp(u, grad(perm(AA + 1), x, y, z - 1), grad(perm(BA + 1), x - 1, y, z - 1)),
                     lerp(u, grad(perm(AB + 1), x, y - 1, z - 1),
                          grad(perm(BB + 1), x - 1, y - 1, z - 1))));
}

Color entry_color(const ColorMapEntry& e, const TextureContext& c) {
    return e.texture ? e.texture->eval(c) : e.color;
}

Wave wave_from(const std::string& name) {
    if (name == "triangle") return Wave::triangle;
    if (name == "sine") return Wave::sine;
    if (name == "scallop") return Wave::scallop;
    if (name == "cubic") return Wave::cubic;
    if (name == "poly") return Wave::poly;
    return Wave::ramp;
}

} // namespace

double noise01(const Vec3d& p) {
    return std::clamp(0.5 + 0.5 * improved_noise(p.x, p.y, p.z), 0.0, 1.0);
}

Vec3d dnoise(const Vec3d& p) {
    // Offsets far apart in lattice units, so that the three components are uncorrelated.
    return Vec3d(improved_noise(p.x + 31.416, p.y + 47.853, p.z + 12.793),
                 improved_noise(p.x - 89.123, p.y + 13.517, p.z - 65.345),
                 improved_noise(p.x + 52.781, p.y - 77.237, p.z + 98.456));
}

Vec3d turbulence_offset(const Vec3d& p, const Turbulence& t) {
    Vec3d sum(0, 0, 0);
    double weight = 1.0, scale = 1.0;
    for (int i = 0; i < t.octaves; ++i) {
        sum += dnoise(p * scale) * weight;
        weight *= t.omega;
        scale *= t.lambda;
    }
    return Vec3d(sum.x * t.amount.x, sum.y * t.amount.y, sum.z * t.amount.z);
}

double turbulence_sum(const Vec3d& p, int octaves, double omega, double lambda) {
    double sum = 0.0, weight = 1.0, scale = 1.0;
    for (int i = 0; i < octaves; ++i) {
        sum += weight * std::fabs(2.0 * noise01(p * scale) - 1.0);
        weight *= omega;
        scale *= lambda;
    }
    return sum;
}

// Fitted to POV-Ray 3.7.0.10 renders (tools/measure_waves.py, residual within the 16-bit
// quantisation); index k is the centre number_of_waves k + 1 adds.
constexpr std::array<std::array<double, 3>, k_wave_centres> k_centres = {
    {{-0.604378, 0.492048, -0.626591},
     {-0.552573, -0.246075, -0.796310},
     {-0.444551, 0.623330, 0.643300},
     {0.496585, 0.668949, 0.553092},
     {-0.064371, -0.805951, -0.588471},
     {0.246190, -0.914557, -0.320899},
     {-0.666089, -0.591879, -0.453878},
     {-0.520490, -0.386027, -0.761626},
     {0.137949, -0.704642, -0.696024},
     {0.564896, 0.722042, -0.399435}}};
constexpr std::array<double, k_wave_centres> k_frequencies = {
    0.919116, 0.960041, 0.433170, 0.709301, 0.689189,
    0.991444, 0.782973, 0.400667, 0.229672, 0.168513};

Vec3d wave_centre(int i) {
    const auto& c = k_centres[static_cast<std::size_t>(std::clamp(i, 0, k_wave_centres - 1))];
    return Vec3d(c[0], c[1], c[2]);
}

double wave_frequency(int i) {
    return k_frequencies[static_cast<std::size_t>(std::clamp(i, 0, k_wave_centres - 1))];
}

double WaveForm::apply(double v) const {
    if (frequency != 1.0 || phase != 0.0) {
        v = std::fmod(v * frequency + phase, 1.0);
        if (v < 0.0) v += 1.0;
    } else if (v < 0.0 || v > 1.0) {
        v -= std::floor(v);
    }
    constexpr double pi = 3.14159265358979323846;
    switch (type) {
    case Wave::ramp:
        return v;
    case Wave::triangle:
        return v < 0.5 ? 2.0 * v : 2.0 - 2.0 * v;
    case Wave::sine:
        return 0.5 + 0.5 * std::sin(2.0 * pi * v);
    case Wave::scallop:
        return std::fabs(std::sin(pi * v));
    case Wave::cubic:
        return v * v * (3.0 - 2.0 * v);
    case Wave::poly:
        return std::pow(v, exponent);
    }
    return v;
}

MapBlend color_map_blend(const ColorMap& map, double v) {
    MapBlend out;
    if (v < map.front().value) return out;
    // The first entry whose value exceeds v: v lies in [entry before, that entry).
    auto hi = std::upper_bound(map.begin(), map.end(), v,
                               [](double x, const ColorMapEntry& e) { return x < e.value; });
    if (hi == map.end()) {
        out.first = out.second = map.size() - 1;
        return out;
    }
    out.second = static_cast<std::size_t>(hi - map.begin());
    out.first = out.second - 1;
    const ColorMapEntry& lo = map[out.first];
    const double span = hi->value - lo.value; // > 0: upper_bound skipped equal values
    out.t = (v - lo.value) / span;
    return out;
}

Color eval_color_map(const ColorMap& map, double v, const TextureContext& context) {
    if (map.empty()) return Color(0.0f);
    const MapBlend b = color_map_blend(map, v);
    if (b.first == b.second) return entry_color(map[b.first], context);
    const Color lo = entry_color(map[b.first], context), hi = entry_color(map[b.second], context);
    // (1 - t)·a + t·b, as POV-Ray blends colour map entries (§3.4.6.1.2 "linear interpolation").
    return lo * static_cast<float>(1.0 - b.t) + hi * static_cast<float>(b.t);
}

bool color_map_uses_uv(const ColorMap& map) {
    return std::any_of(map.begin(), map.end(),
                       [](const ColorMapEntry& e) { return e.texture && e.texture->uses_uv(); });
}

ParamSpec texture_transform_param() {
    return {"transform",
            ParamType::transform,
            Mat4d(),
            0,
            0,
            "the pattern's own transform (pattern space to world); the pattern is evaluated at "
            "inverse(transform)·p",
            {},
            false,
            false};
}

Vec3d PatternSpace::warped(const Vec3d& world) const {
    return warp_point(*m_warps, m_identity ? world : transform_point(m_inverse, world));
}

ParamSpec texture_warps_param() {
    return {"warps",
            ParamType::warps,
            WarpList(),
            0,
            0,
            "POV-Ray's warps and transforms in the order written (each acts on the pattern as the "
            "ones before left it): repeat, black_hole, turbulence, planar, spherical, "
            "cylindrical, toroidal, cubic, transform; colours only, not as a normal",
            {},
            false,
            false};
}

std::vector<ParamSpec> pattern_params(const std::string& default_wave, ColorMap default_map) {
    return {
        texture_transform_param(),
        texture_warps_param(),
        {"color_map",
         ParamType::color_map,
         std::move(default_map),
         0.0,
         1e6,
         "[value, colour or texture] entries: below the first value its colour, above the last "
         "the last, linear in between (POV-Ray color_map / pigment_map)",
         {},
         false,
         false},
        {"wave",
         ParamType::string,
         default_wave,
         0,
         0,
         "wave form applied to the pattern value before the colour map",
         {"ramp", "triangle", "sine", "scallop", "cubic", "poly"},
         false,
         false},
        {"exponent", ParamType::number, 1.0, 1e-6, 1e6, "poly wave exponent", {}, false, false},
        {"frequency",
         ParamType::number,
         1.0,
         -1e6,
         1e6,
         "the colour map repeats this many times per cycle of the pattern",
         {},
         false,
         false},
        {"phase", ParamType::number, 0.0, -1e6, 1e6, "shift of the colour map", {}, false, false},
        {"turbulence",
         ParamType::vec3,
         Vec3d(0, 0, 0),
         0,
         1e6,
         "classic turbulence: displacement per axis, in pattern space (POV-Ray: turbulence first, "
         "then the transforms)",
         {},
         false,
         false},
        {"octaves", ParamType::integer, 6LL, 1, 9, "turbulence octaves", {}, false, false},
        {"omega",
         ParamType::number,
         0.5,
         -1e6,
         1e6,
         "turbulence: each octave's weight relative to the one before",
         {},
         false,
         false},
        {"lambda",
         ParamType::number,
         2.0,
         -1e6,
         1e6,
         "turbulence: each octave's frequency relative to the one before",
         {},
         false,
         false},
        {"amount",
         ParamType::number,
         0.5,
         -1e6,
         1e6,
         "as a material's normal: the depth of the bumps (POV-Ray's Amount or bump_size; "
         "negative inverts them)",
         {},
         false,
         false},
        {"accuracy",
         ParamType::number,
         0.02,
         1e-9,
         1e6,
         "as a material's normal: the distance of the samples the gradient is taken from "
         "(patterns other than bumps, dents, wrinkles, ripples and waves)",
         {},
         false,
         false},
    };
}

PatternTexture::PatternTexture(const ParamValues& p)
    : m_transform(p.transform("transform")), m_inverse(p.transform("transform").inverse()),
      m_identity(p.transform("transform") == Mat4d()), m_warps(p.warps("warps")),
      m_map(p.color_map("color_map")) {
    m_turbulence.amount = p.vec3("turbulence");
    m_turbulence.octaves = static_cast<int>(p.integer("octaves"));
    m_turbulence.omega = p.number("omega");
    m_turbulence.lambda = p.number("lambda");
    m_wave.type = wave_from(p.string("wave"));
    m_wave.exponent = p.number("exponent");
    m_wave.frequency = p.number("frequency");
    m_wave.phase = p.number("phase");
    m_normal.amount = p.number("amount");
    m_normal.accuracy = p.number("accuracy");
    m_uses_uv = color_map_uses_uv(m_map);
}

double PatternTexture::raw_value(const Vec3d& world) const {
    Vec3d q = m_identity ? world : transform_point(m_inverse, world);
    if (!m_warps.empty()) q = warp_point(m_warps, q);
    if (m_turbulence.active()) q += turbulence_offset(q, m_turbulence);
    return value(q);
}

Color PatternTexture::eval(const TextureContext& context) const {
    return eval_color_map(m_map, m_wave.apply(raw_value(context.position)), context);
}

Vec3d PatternTexture::perturb(const TextureContext& context, const Vec3d& n) const {
    if (m_identity) return perturb_pattern(context.position, n).normalized();
    const Vec3d q = transform_point(m_inverse, context.position);
    // Pattern space is world·inverse, so a world normal goes there with the inverse of that
    // map (m_transform) and comes back with m_inverse (glint/core/math.h, transform_normal).
    const Vec3d np = transform_normal(m_transform, n).normalized();
    return transform_normal(m_inverse, perturb_pattern(q, np)).normalized();
}

Vec3d PatternTexture::perturb_pattern(const Vec3d& q, const Vec3d& n) const {
    // The corners of a regular tetrahedron (unit vectors): Σ d_i d_iᵀ = (4/3)·I, so for a
    // linear v, Σ v(q + δ·d_i)·d_i = (4/3)·δ·∇v. Its orientation is POV-Ray 3.7's, measured
    // (docs/povray-compat.md "Pigment patterns as normals"): one corner on +y, one in the xy
    // plane at +x. Any orientation is exact for a linear v; only this one also reproduces
    // POV-Ray's normal where v curves or jumps (a sine wave, a ramp's wrap).
    constexpr double a = 0.94280904158206337; // 2√2/3
    constexpr double b = 0.47140452079103169; // √2/3
    constexpr double e = 0.81649658092772603; // √6/3
    constexpr double t = 1.0 / 3.0;
    static constexpr std::array<std::array<double, 3>, 4> k_corners = {
        {{a, -t, 0}, {-b, -t, e}, {-b, -t, -e}, {0, 1, 0}}};
    const double delta = m_normal.accuracy;
    Vec3d g(0, 0, 0);
    for (const auto& c : k_corners) {
        const Vec3d d(c[0], c[1], c[2]);
        g += d * m_wave.apply(value(turbulent(q + d * delta)));
    }
    g *= 3.0 / (4.0 * delta);
    return n - g * (k_normal_slope * m_normal.amount);
}

} // namespace glint
