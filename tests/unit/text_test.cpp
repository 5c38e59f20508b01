// The text solid (glint/geometry/glyph.h, font.h) against closed forms and against POV-Ray's
// layout measured from its renders: the caps and walls of a glyph, the counter of an 'o', the
// inside test, advances and kerning, and, over many random lines, that the crossings alternate
// and agree with the inside test between them.
#include "glint/core/error.h"
#include "glint/geometry/font.h"
#include "glint/geometry/solid.h"
#include "glint/geometry/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace glint;

namespace {

const std::string k_timrom = "/usr/share/povray-3.7/include/timrom.ttf";
const std::string k_cyrvetic = "/usr/share/povray-3.7/include/cyrvetic.ttf";

std::vector<SolidShape> text(const std::string& font, const std::string& s, double thickness,
                             Vec3d offset = Vec3d(0.0), const Mat4d& place = Mat4d()) {
    const TextLayout layout = layout_text(font, s, thickness, offset, SourceLoc{});
    std::vector<SolidShape> out;
    for (const auto& g : layout.glyphs) {
        SolidShape shape;
        shape.kind = SolidKind::glyph;
        shape.glyph = g;
        shape.to_render = place;
        shape.to_object = place.inverse();
        out.push_back(shape);
    }
    return out;
}

// Membership along the line from the crossings: inside after an entering crossing.
void expect_consistent(const SolidShape& s, const Vec3d& o, const Vec3d& d) {
    const CrossingList c = solid_crossings(s, o, d);
    ASSERT_EQ(c.count % 2, 0) << "odd crossing count for o=" << o << " d=" << d;
    for (int i = 0; i < c.count; ++i) {
        const bool entering = c.at[i].normal.dot(d) < 0.0;
        EXPECT_EQ(entering, i % 2 == 0) << "crossing " << i << " of " << c.count;
        if (i + 1 < c.count && c.at[i + 1].t - c.at[i].t > 1e-9) {
            const Vec3d mid = o + d * (0.5 * (c.at[i].t + c.at[i + 1].t));
            EXPECT_EQ(solid_inside(s, mid), i % 2 == 0)
                << "between crossings " << i << ", " << i + 1 << " at " << mid;
        }
    }
}

} // namespace

TEST(Text, RayAlongZThroughAStemHitsBothCaps) {
    // timrom's 'I' spans x in [0, 0.296] after the first glyph's bearing is cancelled (its
    // outline is x ∈ [23, 319] of 1000 units; POV-Ray's render of it spans [0, 0.296]).
    const auto g = text(k_timrom, "I", 0.25);
    ASSERT_EQ(g.size(), 1u);
    const CrossingList down = solid_crossings(g[0], Vec3d(0.148, 0.34, 5.0), Vec3d(0, 0, -1));
    ASSERT_EQ(down.count, 2);
    EXPECT_DOUBLE_EQ(5.0 - down.at[0].t, 0.25); // first hit at z = thickness
    EXPECT_DOUBLE_EQ(down.at[0].normal.z, 1.0);
    EXPECT_DOUBLE_EQ(5.0 - down.at[1].t, 0.0);
    EXPECT_DOUBLE_EQ(down.at[1].normal.z, -1.0);
    const FirstCrossing first =
        solid_first_crossing(g[0], Vec3d(0.148, 0.34, 5.0), Vec3d(0, 0, -1), 0.0, 1e30, false);
    ASSERT_TRUE(first.found);
    EXPECT_DOUBLE_EQ(first.at.t, 4.75);
}

TEST(Text, TheCounterOfAnOIsEmpty) {
    // timrom's 'o': x ∈ [32, 474], y ∈ [−10, 469] units; its centre is the counter.
    const auto g = text(k_timrom, "o", 1.0);
    ASSERT_EQ(g.size(), 1u);
    const Vec3d centre(0.221, 0.23, 0.0);
    EXPECT_EQ(solid_crossings(g[0], centre + Vec3d(0, 0, -3), Vec3d(0, 0, 1)).count, 0);
    EXPECT_FALSE(solid_inside(g[0], centre + Vec3d(0, 0, 0.5)));
    // Across it, along x: the ring's two strokes, four walls.
    const CrossingList across = solid_crossings(g[0], Vec3d(-1, 0.23, 0.5), Vec3d(1, 0, 0));
    ASSERT_EQ(across.count, 4);
    EXPECT_LT(across.at[0].normal.x, -0.99);
    EXPECT_GT(across.at[1].normal.x, 0.99);
    EXPECT_LT(across.at[1].t - 1.0, 0.221); // the inner wall is left of the centre
    EXPECT_GT(across.at[2].t - 1.0, 0.221);
    expect_consistent(g[0], Vec3d(-1, 0.23, 0.5), Vec3d(1, 0, 0));
}

TEST(Text, InsideTestAtChosenPoints) {
    const auto g = text(k_timrom, "I", 0.5);
    EXPECT_TRUE(solid_inside(g[0], Vec3d(0.148, 0.34, 0.25)));
    EXPECT_FALSE(solid_inside(g[0], Vec3d(0.148, 0.34, -0.01))); // in front of the cap
    EXPECT_FALSE(solid_inside(g[0], Vec3d(0.148, 0.34, 0.51)));  // behind the back cap
    EXPECT_FALSE(solid_inside(g[0], Vec3d(0.148, 0.70, 0.25)));  // above the glyph
    EXPECT_FALSE(solid_inside(g[0], Vec3d(0.148, -0.01, 0.25))); // below the baseline
}

TEST(Text, AdvancesAndKerningAsPovRayLaysThemOut) {
    // Measured from POV-Ray 3.7 renders at 1000 pixels per unit (orthographic, timrom):
    // "I" spans [0, 0.296]; "II" with offset <0.1, 0.05, 0> puts the second at x = 0.442, y + 0.05:
    // the advance of 'I' is 0.342 (timrom's hmtx: 342 of 1000 units) plus the offset;
    // "AV" ends at x = 1.278: A's bearing (6 units) cancelled, then kerning A–V −187 units.
    const auto one = text(k_timrom, "I", 1.0);
    EXPECT_NEAR(one[0].glyph->lo[0], 0.0, 1e-15);
    EXPECT_NEAR(one[0].glyph->hi[0], 0.296, 1e-12);
    const auto two = text(k_timrom, "II", 1.0, Vec3d(0.1, 0.05, 0.0));
    ASSERT_EQ(two.size(), 2u);
    EXPECT_NEAR(two[1].glyph->lo[0] - two[0].glyph->lo[0], 0.442, 1e-12);
    EXPECT_NEAR(two[1].glyph->lo[1] - two[0].glyph->lo[1], 0.05, 1e-12);
    EXPECT_NEAR(two[1].glyph->hi[1], 0.73, 1e-12);
    const auto av = text(k_timrom, "AV", 1.0);
    ASSERT_EQ(av.size(), 2u);
    EXPECT_NEAR(av[1].glyph->hi[0], 1.278, 1e-12);
    // An offset's z moves each character's extrusion back.
    const auto deep = text(k_timrom, "II", 0.3, Vec3d(0.0, 0.0, 0.2));
    EXPECT_DOUBLE_EQ(deep[1].glyph->z0, 0.2);
    EXPECT_DOUBLE_EQ(deep[1].glyph->z1, 0.5);
    // A space draws nothing but advances (timrom: 254 units); POV-Ray's " I" starts at 0.277.
    const auto space = text(k_timrom, " I", 1.0);
    ASSERT_EQ(space.size(), 1u);
    EXPECT_NEAR(space[0].glyph->lo[0], 0.277, 1e-12);
}

TEST(Text, CrossingsAlternateAndAgreeWithTheInsideTest) {
    // Random lines through the glyphs' boxes, in every direction, through a curved font (timrom)
    // and a straight-edged one (cyrvetic), including rays in the plane of a cap (dz = 0).
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const std::string& font : {k_timrom, k_cyrvetic}) {
        const auto g = text(font, "gS@&eBW", 0.3, Vec3d(0.02, 0.0, 0.0));
        for (const SolidShape& s : g) {
            const GlyphOutline& o = *s.glyph;
            for (int i = 0; i < 300; ++i) {
                const Vec3d p(o.lo[0] + (o.hi[0] - o.lo[0]) * (0.5 + 0.5 * u(rng)),
                              o.lo[1] + (o.hi[1] - o.lo[1]) * (0.5 + 0.5 * u(rng)),
                              0.15 + 0.2 * u(rng));
                Vec3d d(u(rng), u(rng), i % 5 == 0 ? 0.0 : u(rng));
                if (d.length() == 0.0) continue;
                expect_consistent(s, p - d * 3.0, d);
            }
        }
    }
}

TEST(Text, TransformedTextKeepsItsCrossings) {
    // Scaled by 2 and moved: the cap hit of the 'I' stem moves with it.
    const Mat4d place = scaling(Vec3d(2.0)) * translation(Vec3d(10, 0, 0));
    const auto g = text(k_timrom, "I", 0.25, Vec3d(0.0), place);
    const CrossingList c = solid_crossings(g[0], Vec3d(10.296, 0.68, -1.0), Vec3d(0, 0, 1));
    ASSERT_EQ(c.count, 2);
    EXPECT_NEAR(c.at[0].t, 1.0, 1e-14);
    EXPECT_NEAR(c.at[1].t, 1.5, 1e-14);
    Vec3d lo, hi;
    solid_bounds(g[0], lo, hi);
    EXPECT_NEAR(lo.x, 10.0, 1e-12);
    EXPECT_NEAR(hi.x, 10.592, 1e-12);
    EXPECT_NEAR(hi.z, 0.5, 1e-15);
}

TEST(Text, BadFontAndStringAreErrors) {
    try {
        (void)layout_text("/nonexistent/font.ttf", "a", 1.0, Vec3d(0.0), SourceLoc{"s.yaml", 3, 4});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::missing_file);
        EXPECT_EQ(e.diagnostics().at(0).format(),
                  "s.yaml:3:4: error: font \"/nonexistent/font.ttf\": FreeType cannot read it as "
                  "a TrueType font");
    }
    try {
        (void)layout_text(k_timrom, "a\xff", 1.0, Vec3d(0.0), SourceLoc{"s.yaml", 1, 2});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::scene);
        EXPECT_EQ(e.diagnostics().at(0).format(),
                  "s.yaml:1:2: error: text string: not valid UTF-8");
    }
}
