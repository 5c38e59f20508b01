// Camera rays against the course-notes formula: y = tan(fov/2), x = aspect·y, view plane at
// z = −1, a ray through each pixel centre, row 0 at the top.
#include "glint/render/camera.h"
#include "glint/render/sampler.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace glint;

TEST(Camera, PerspectiveRaysThroughPixelCentres) {
    CameraDesc desc;
    desc.fov_degrees = 60.0;
    const int w = 7, h = 5;
    Camera cam(desc, w, h, Vec3d(0.0));
    const double ty = std::tan(radians(30.0));
    const double aspect = double(w) / h;
    for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) {
            const Ray ray = cam.generate(c + 0.5, r + 0.5);
            const double y = ty * (1.0 - 2.0 * (r + 0.5) / h);
            const double x = aspect * ty * (2.0 * (c + 0.5) / w - 1.0);
            const Vec3d expected = Vec3d(x, y, -1.0).normalized();
            EXPECT_NEAR(ray.direction.x, expected.x, 1e-7);
            EXPECT_NEAR(ray.direction.y, expected.y, 1e-7);
            EXPECT_NEAR(ray.direction.z, expected.z, 1e-7);
            EXPECT_EQ(ray.origin, Vec3f(0.0f));
        }
    }
    // The image edges span exactly the field of view.
    const Ray top = cam.generate(w / 2.0, 0.0);
    EXPECT_NEAR(std::atan2(top.direction.y, -top.direction.z), radians(30.0), 1e-7);
}

TEST(Camera, LookAtBasisAndExplicitAspect) {
    CameraDesc desc;
    desc.position = {10, 0, 0};
    desc.look_at = {0, 0, 0}; // looking down -x: right is -z... (forward × up)
    desc.fov_degrees = 90.0;
    desc.aspect = 2.0;
    Camera cam(desc, 100, 100, desc.position);
    EXPECT_NEAR(cam.forward().x, -1.0, 1e-15);
    EXPECT_NEAR(cam.right().z, -1.0, 1e-15);
    EXPECT_NEAR(cam.up().y, 1.0, 1e-15);
    // Right edge centre: x = aspect·tan(45°) = 2 along right, 1 along forward.
    const Ray ray = cam.generate(100.0, 50.0);
    const Vec3d expected = Vec3d(-1.0, 0.0, -2.0).normalized();
    EXPECT_NEAR(ray.direction.x, expected.x, 1e-7);
    EXPECT_NEAR(ray.direction.z, expected.z, 1e-7);
    // Render space: the camera sits at the origin.
    EXPECT_EQ(ray.origin, Vec3f(0.0f));
}

TEST(Camera, Orthographic) {
    CameraDesc desc;
    desc.type = CameraType::orthographic;
    desc.height = 4.0;
    Camera cam(desc, 200, 100, Vec3d(0.0));
    const Ray corner = cam.generate(0.0, 0.0);
    EXPECT_NEAR(corner.origin.x, -4.0, 1e-6); // aspect 2, half height 2
    EXPECT_NEAR(corner.origin.y, 2.0, 1e-6);
    EXPECT_EQ(corner.direction, Vec3f(0, 0, -1));
}

TEST(Sampler, OneSampleIsThePixelCentre) {
    const SamplePoint p = pixel_sample(123, 0, 1, 0);
    EXPECT_EQ(p.x, 0.5);
    EXPECT_EQ(p.y, 0.5);
}

TEST(Sampler, PermutationIsABijection) {
    for (std::uint32_t length : {1u, 2u, 3u, 7u, 16u, 100u, 1000u}) {
        std::set<std::uint32_t> seen;
        for (std::uint32_t i = 0; i < length; ++i) seen.insert(permute_index(i, length, 0xabcdu));
        EXPECT_EQ(seen.size(), length);
        EXPECT_LT(*seen.rbegin(), length);
    }
}

TEST(Sampler, StratifiedInTwoDimensionsAndEachProjection) {
    for (std::uint32_t spp : {4u, 9u, 16u, 64u}) {
        const auto m = static_cast<std::uint32_t>(std::sqrt(double(spp)));
        std::set<std::pair<int, int>> cells;
        std::set<int> xs, ys;
        for (std::uint32_t s = 0; s < spp; ++s) {
            const SamplePoint p = pixel_sample(42, s, spp, 7);
            ASSERT_GE(p.x, 0.0);
            ASSERT_LT(p.x, 1.0);
            ASSERT_GE(p.y, 0.0);
            ASSERT_LT(p.y, 1.0);
            cells.insert({int(p.x * m), int(p.y * m)});
            xs.insert(int(p.x * spp));
            ys.insert(int(p.y * spp));
        }
        EXPECT_EQ(cells.size(), spp) << spp; // one sample per m×m cell
        EXPECT_EQ(xs.size(), spp) << spp;    // N-rooks in x
        EXPECT_EQ(ys.size(), spp) << spp;    // and in y
    }
}

TEST(Sampler, DependsOnlyOnPixelSampleAndSeed) {
    const SamplePoint a = pixel_sample(5, 3, 16, 1);
    const SamplePoint b = pixel_sample(5, 3, 16, 1);
    const SamplePoint c = pixel_sample(6, 3, 16, 1);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_NE(a.x, c.x);
}

// POV-Ray's camera model (docs/scene-format.md "Camera vectors", povray-3.7.md §1): pixel
// (c, r) looks along direction + x0·right + y0·up, x0 = (c + ½)/W − ½, y0 = ½ − (r + ½)/H, with
// no aspect ratio applied and either handedness.
TEST(Camera, VectorsSpanTheImageAsPovRayDoes) {
    CameraDesc desc;
    desc.position = Vec3d(1, 2, 3);
    desc.vectors = CameraDesc::Vectors{Vec3d(0, 0, 1.5), Vec3d(-1.33, 0, 0), Vec3d(0, 0.8, 0)};
    const Camera cam(desc, 8, 4, Vec3d(0, 0, 0));
    const Ray ray = cam.generate(6.5, 0.5); // pixel (6, 0)
    const double x0 = 6.5 / 8 - 0.5, y0 = 0.5 - 0.5 / 4;
    const Vec3d expected =
        (Vec3d(0, 0, 1.5) + Vec3d(-1.33, 0, 0) * x0 + Vec3d(0, 0.8, 0) * y0).normalized();
    EXPECT_NEAR(ray.precise_direction.x, expected.x, 1e-15);
    EXPECT_NEAR(ray.precise_direction.y, expected.y, 1e-15);
    EXPECT_NEAR(ray.precise_direction.z, expected.z, 1e-15);
    EXPECT_EQ(ray.precise_origin, Vec3d(1, 2, 3));

    desc.type = CameraType::orthographic;
    const Camera ortho(desc, 8, 4, Vec3d(0, 0, 0));
    const Ray o = ortho.generate(6.5, 0.5);
    EXPECT_NEAR(o.precise_origin.x, 1 - 1.33 * x0, 1e-15);
    EXPECT_NEAR(o.precise_origin.y, 2 + 0.8 * y0, 1e-15);
    EXPECT_EQ(o.precise_direction, Vec3d(0, 0, 1));
}

TEST(Camera, VectorsInYamlRejectLookAtAndCoplanarVectors) {
    try {
        (void)test::scene_desc("glint: 1\ncamera: {direction: [0, 0, 1], right: [1, 0, 0], up: "
                               "[0, 0, 2], look_at: [0, 0, 5]}\n");
        FAIL() << "no error";
    } catch (const Error& e) {
        ASSERT_EQ(e.diagnostics().size(), 2u);
        EXPECT_EQ(e.diagnostics()[0].message,
                  "camera key \"look_at\": not used with direction/right/up (the vectors span "
                  "the view; remove \"look_at\")");
        EXPECT_EQ(e.diagnostics()[1].message,
                  "camera key \"direction\": direction, right and up are zero or lie in one "
                  "plane (expected three independent vectors)");
    }
}

namespace {

// POV-Ray's vectors with lengths that are not 1 (direction 3, right 2, up 1.5) and a 160°
// cylinder camera of type `type` (glint/render/camera_cylinder.h).
CameraDesc cylinder_desc(int type) {
    CameraDesc desc;
    desc.type = CameraType::cylinder;
    desc.cylinder = type;
    desc.angle_degrees = 160.0;
    desc.vectors = CameraDesc::Vectors{Vec3d(0, 0, 3), Vec3d(2, 0, 0), Vec3d(0, 1.5, 0)};
    return desc;
}

void expect_ray(const Ray& ray, const Vec3d& origin, const Vec3d& direction) {
    const Vec3d d = direction.normalized();
    EXPECT_NEAR(ray.precise_origin.x, origin.x, 1e-12);
    EXPECT_NEAR(ray.precise_origin.y, origin.y, 1e-12);
    EXPECT_NEAR(ray.precise_origin.z, origin.z, 1e-12);
    EXPECT_NEAR(ray.precise_direction.x, d.x, 1e-12);
    EXPECT_NEAR(ray.precise_direction.y, d.y, 1e-12);
    EXPECT_NEAR(ray.precise_direction.z, d.z, 1e-12);
}

} // namespace

TEST(Camera, CylinderType1TurnsAcrossAndTiltsByUp) {
    const Camera cam(cylinder_desc(1), 160, 120, Vec3d(0.0));
    const double a = radians(80.0); // half of 160° at the image's right edge
    expect_ray(cam.generate(160.0, 60.0), Vec3d(0.0), Vec3d(std::sin(a), 0, std::cos(a)));
    expect_ray(cam.generate(0.0, 60.0), Vec3d(0.0), Vec3d(-std::sin(a), 0, std::cos(a)));
    // The top edge: y0 = 1/2, so the ray rises |up|/2 = 0.75 per unit across the axis.
    expect_ray(cam.generate(80.0, 0.0), Vec3d(0.0), Vec3d(0, 0.75, 1));
}

TEST(Camera, CylinderType2TurnsDownAndShiftsByRight) {
    const Camera cam(cylinder_desc(2), 160, 120, Vec3d(0.0));
    const double a = radians(80.0);
    expect_ray(cam.generate(80.0, 0.0), Vec3d(0.0), Vec3d(0, std::sin(a), std::cos(a)));
    expect_ray(cam.generate(80.0, 120.0), Vec3d(0.0), Vec3d(0, -std::sin(a), std::cos(a)));
    expect_ray(cam.generate(160.0, 60.0), Vec3d(0.0), Vec3d(1, 0, 1)); // |right|/2 = 1
}

TEST(Camera, CylinderTypes3And4MoveTheEyeAlongTheAxis) {
    const double a = radians(40.0); // a quarter of the way from the centre: 160°/4
    const Camera three(cylinder_desc(3), 160, 120, Vec3d(0.0));
    expect_ray(three.generate(120.0, 0.0), Vec3d(0, 0.75, 0), Vec3d(std::sin(a), 0, std::cos(a)));
    expect_ray(three.generate(80.0, 120.0), Vec3d(0, -0.75, 0), Vec3d(0, 0, 1));
    const Camera four(cylinder_desc(4), 160, 120, Vec3d(0.0));
    expect_ray(four.generate(0.0, 30.0), Vec3d(-1, 0, 0), Vec3d(0, std::sin(a), std::cos(a)));
}

TEST(Camera, CylinderDifferentialsMatchFiniteDifferences) {
    // d(ray)/d(pixel) against central differences of generate(), for every type.
    for (int type = 1; type <= 4; ++type) {
        const Camera cam(cylinder_desc(type), 160, 120, Vec3d(0.0));
        const double px = 37.25, py = 91.5, h = 1e-4;
        const RayDifferential rd = cam.differential(px, py, 1.0);
        const Ray x0 = cam.generate(px - h, py), x1 = cam.generate(px + h, py);
        const Ray y0 = cam.generate(px, py - h), y1 = cam.generate(px, py + h);
        const Vec3d dodx = (x1.precise_origin - x0.precise_origin) / (2 * h);
        const Vec3d dody = (y1.precise_origin - y0.precise_origin) / (2 * h);
        const Vec3d dddx = (x1.precise_direction - x0.precise_direction) / (2 * h);
        const Vec3d dddy = (y1.precise_direction - y0.precise_direction) / (2 * h);
        EXPECT_LT((rd.dodx - dodx).length(), 1e-7) << "type " << type;
        EXPECT_LT((rd.dody - dody).length(), 1e-7) << "type " << type;
        EXPECT_LT((rd.dddx - dddx).length(), 1e-7) << "type " << type;
        EXPECT_LT((rd.dddy - dddy).length(), 1e-7) << "type " << type;
    }
}

namespace {

// POV-Ray's vectors with lengths that are not 1 (direction 3, right 2, up 1.5), an angular
// camera of `type` (glint/render/camera_angular.h) and its angle(s).
CameraDesc angular_desc(CameraType type, double angle, double vertical = 0.0) {
    CameraDesc desc;
    desc.type = type;
    desc.angle_degrees = angle;
    desc.vertical_angle_degrees = vertical;
    desc.vectors = CameraDesc::Vectors{Vec3d(0, 0, 3), Vec3d(2, 0, 0), Vec3d(0, 1.5, 0)};
    return desc;
}

} // namespace

TEST(Camera, FisheyeAngleGrowsWithTheRadiusInRightAndUpUnits) {
    // x = x0·|right|, y = y0·|up|: at 160×120 the circle (radius 1/2) reaches x0 = 1/4 (40
    // pixels) across and y0 = 1/3 (40 pixels) up, where the ray is 180°/2 from the direction.
    const Camera cam(angular_desc(CameraType::fisheye, 180.0), 160, 120, Vec3d(0.0));
    expect_ray(cam.generate(80.0, 60.0), Vec3d(0.0), Vec3d(0, 0, 1));
    expect_ray(cam.generate(120.0, 60.0), Vec3d(0.0), Vec3d(1, 0, 0));
    expect_ray(cam.generate(80.0, 20.0), Vec3d(0.0), Vec3d(0, 1, 0));
    // Half-way out on the diagonal: r = 1/4, so 45° from the direction, towards (1, 1)/√2.
    const double d = 10.0 * std::sqrt(2.0); // pixels along each axis
    expect_ray(cam.generate(80.0 + d, 60.0 - d), Vec3d(0.0), Vec3d(0.5, 0.5, std::sqrt(0.5)));
    EXPECT_TRUE(cam.sees(120.0, 60.0));
    // Outside the circle: no ray (POV-Ray's black pixel); generate() gives the direction.
    EXPECT_FALSE(cam.sees(121.0, 60.0));
    EXPECT_FALSE(cam.sees(0.0, 0.0));
    expect_ray(cam.generate(0.0, 0.0), Vec3d(0.0), Vec3d(0, 0, 1));
}

TEST(Camera, UltraWideAngleTurnsEachAxisByItsAngle) {
    // a = x0·A across; b = y0·A·|up|/|right| up (here 0.75·A): the ray is
    // sin a·R̂ + sin b·Û + cos a·cos b·D̂.
    const Camera cam(angular_desc(CameraType::ultra_wide_angle, 180.0), 160, 120, Vec3d(0.0));
    const double a = radians(45.0), b = radians(67.5);
    expect_ray(cam.generate(120.0, 60.0), Vec3d(0.0), Vec3d(std::sin(a), 0, std::cos(a)));
    expect_ray(cam.generate(80.0, 0.0), Vec3d(0.0), Vec3d(0, std::sin(b), std::cos(b)));
    expect_ray(cam.generate(160.0, 0.0), Vec3d(0.0), Vec3d(1, std::sin(b), 0));
    EXPECT_TRUE(cam.sees(0.0, 0.0));
}

TEST(Camera, PanoramicSpansHalfATurnEachWayOnTheVectorsEllipsoid) {
    // a = x0·180°, b = y0·180°, and the ray cos b·(sin a·R + cos a·D) + sin b·U with the
    // vectors as written: a quarter across is (2 sin 45°, 0, 3 cos 45°); the angle is unused.
    const Camera cam(angular_desc(CameraType::panoramic, 30.0), 160, 120, Vec3d(0.0));
    expect_ray(cam.generate(120.0, 60.0), Vec3d(0.0), Vec3d(2, 0, 3));
    expect_ray(cam.generate(80.0, 30.0), Vec3d(0.0), Vec3d(0, 1.5, 3));
    expect_ray(cam.generate(160.0, 60.0), Vec3d(0.0), Vec3d(1, 0, 0));
    expect_ray(cam.generate(80.0, 0.0), Vec3d(0.0), Vec3d(0, 1, 0));
}

TEST(Camera, SphericalSpansItsHorizontalAndVerticalAngles) {
    // Longitude x0·H and latitude y0·V (H = 200°, V = 100°), whatever the vectors' lengths.
    const Camera cam(angular_desc(CameraType::spherical, 200.0, 100.0), 160, 120, Vec3d(0.0));
    const double a = radians(50.0), b = radians(25.0);
    expect_ray(cam.generate(120.0, 60.0), Vec3d(0.0), Vec3d(std::sin(a), 0, std::cos(a)));
    expect_ray(cam.generate(80.0, 30.0), Vec3d(0.0), Vec3d(0, std::sin(b), std::cos(b)));
    expect_ray(cam.generate(120.0, 30.0), Vec3d(0.0),
               Vec3d(std::cos(b) * std::sin(a), std::sin(b), std::cos(b) * std::cos(a)));
}

TEST(Camera, SphericalWithRightHandedVectorsIsTurnedHalfAround) {
    // direction −z, right +x, up +y (right × up · direction < 0, as a glint scene exports): POV-Ray
    // 3.7 draws the image turned by 180°, so the pixel right of centre looks left and the one
    // above the centre looks down.
    CameraDesc desc = angular_desc(CameraType::spherical, 200.0, 100.0);
    desc.vectors = CameraDesc::Vectors{Vec3d(0, 0, -1), Vec3d(4.0 / 3.0, 0, 0), Vec3d(0, 1, 0)};
    const Camera cam(desc, 160, 120, Vec3d(0.0));
    const double a = radians(50.0), b = radians(25.0);
    expect_ray(cam.generate(120.0, 60.0), Vec3d(0.0), Vec3d(-std::sin(a), 0, -std::cos(a)));
    expect_ray(cam.generate(80.0, 30.0), Vec3d(0.0), Vec3d(0, -std::sin(b), -std::cos(b)));
}

TEST(Camera, AngularDifferentialsMatchFiniteDifferences) {
    const CameraDesc descs[] = {angular_desc(CameraType::fisheye, 200.0),
                                angular_desc(CameraType::ultra_wide_angle, 250.0),
                                angular_desc(CameraType::panoramic, 0.0),
                                angular_desc(CameraType::spherical, 300.0, 170.0)};
    for (const CameraDesc& desc : descs) {
        const Camera cam(desc, 160, 120, Vec3d(0.0));
        const double px = 97.25, py = 51.5, h = 1e-4;
        ASSERT_TRUE(cam.sees(px, py));
        const RayDifferential rd = cam.differential(px, py, 1.0);
        const Ray x0 = cam.generate(px - h, py), x1 = cam.generate(px + h, py);
        const Ray y0 = cam.generate(px, py - h), y1 = cam.generate(px, py + h);
        const Vec3d dddx = (x1.precise_direction - x0.precise_direction) / (2 * h);
        const Vec3d dddy = (y1.precise_direction - y0.precise_direction) / (2 * h);
        const char* name = camera_type_name(desc.type);
        EXPECT_EQ(rd.dodx.length(), 0.0) << name;
        EXPECT_EQ(rd.dody.length(), 0.0) << name;
        EXPECT_LT((rd.dddx - dddx).length(), 1e-7) << name;
        EXPECT_LT((rd.dddy - dddy).length(), 1e-7) << name;
        EXPECT_GT(rd.dddx.length(), 1e-3) << name;
    }
}
