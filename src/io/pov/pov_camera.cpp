// The camera block (reference manual §3.4.2), parsed into pov_value.h's Camera; moved out of
// pov_items.cpp to keep that file readable.
#include "glint/geometry/transform.h"
#include "pov_reader.h"

#include <cmath>
#include <optional>
#include <sstream>

namespace glint::pov {

namespace {

// A number as written in an error text: 5, 2.5, 1e+20.
std::string shown(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

} // namespace

// The camera in POV-Ray's own model (povray-3.7.md §1): modifiers apply in a fixed order
// whatever order they are written in: right, direction, angle, up, sky, location, look_at,
// then the transforms.
Camera Reader::camera_block() {
    expect("{", "after camera");
    Camera c;
    c.loc = peek().loc;
    begin_item();
    std::optional<Vec3d> right, direction, up, sky, location, look_at;
    std::optional<double> angle;
    // `angle H, V`'s V (a plain double: GCC 12 reports a std::optional<double> here as
    // maybe-uninitialized).
    double vertical_angle = 0.0;
    bool has_vertical = false;
    SourceLoc angle_loc, vertical_loc;
    Token vertical_token;    // the `angle` of `angle H, V`
    bool other_type = false; // a projection glint does not have (reported)
    Mat4d transforms;
    bool any_transform = false;
    for (;;) {
        const Token t = next();
        if (t.is("}")) break;
        if (Mat4d m; transform_modifier(t, m)) {
            transforms = transforms * m;
            any_transform = true;
            continue;
        }
        if (t.kind != TokenKind::identifier)
            fail(t.loc, "expected a camera item or '}', got " + t.describe());
        const std::string& w = t.text;
        if (Symbol* s = find(w)) {
            const Value v = postfix(s->value);
            auto q = std::get_if<std::shared_ptr<const Camera>>(&v);
            if (!q) fail(t.loc, "'" + w + "' is " + type_name(v) + ", not a camera");
            c = **q;
        } else if (w == "perspective") {
            c.orthographic = false;
            c.cylinder = 0;
            c.angular.clear();
        } else if (w == "orthographic") {
            c.orthographic = true;
            c.cylinder = 0;
            c.angular.clear();
        } else if (w == "fisheye" || w == "ultra_wide_angle" || w == "panoramic" ||
                   w == "spherical") {
            // Reference manual §3.4.2.2.4–§3.4.2.2.9; the mappings measured (camera_angular.h).
            c.orthographic = false;
            c.cylinder = 0;
            c.angular = w;
        } else if (w == "cylinder") {
            // Reference manual §3.4.2.2.8: "An integer value in the range 1 to 4 must follow".
            const Token at = peek();
            const double n = number();
            if (!(n == 1.0 || n == 2.0 || n == 3.0 || n == 4.0))
                fail(at.loc, "camera cylinder type must be 1, 2, 3 or 4, got " + shown(n));
            c.orthographic = false;
            c.cylinder = static_cast<int>(n);
            c.angular.clear();
        } else if (w == "location") {
            location = vec3();
        } else if (w == "direction") {
            direction = vec3();
        } else if (w == "right") {
            right = vec3();
        } else if (w == "up") {
            up = vec3();
        } else if (w == "sky") {
            sky = vec3();
        } else if (w == "look_at") {
            look_at = vec3();
        } else if (w == "angle") {
            angle_loc = peek().loc;
            angle = number();
            if (peek().is(",")) next();
            has_vertical = false;
            if (starts_value(peek())) {
                // `angle H, V`: the spherical camera's vertical angle (§3.4.2.2.9); checked
                // once the type is known (it may be a declared camera's).
                vertical_loc = peek().loc;
                vertical_angle = number();
                has_vertical = true;
                vertical_token = t;
            }
        } else if (w == "omnimax" || w == "mesh_camera") {
            unsupported(t, "camera " + w);
            other_type = true;
            if (w == "mesh_camera") skip_block(t);
        } else if (w == "aperture" || w == "blur_samples" || w == "focal_point" ||
                   w == "confidence" || w == "variance") {
            unsupported(t, "focal blur");
            (void)expression(false);
            if (w == "blur_samples" && peek().is(",")) {
                next();
                (void)number();
            }
        } else if (w == "normal") {
            unsupported(t, "camera normal");
            skip_block(t);
        } else {
            fail(t.loc, "expected a camera item or '}', got " + t.describe());
        }
    }
    if (right) c.right = *right;
    if (direction) c.direction = *direction;
    if (has_vertical && (c.angular != "spherical" || other_type))
        unsupported(vertical_token, "camera angle with a vertical angle");
    if (!c.angular.empty() && !other_type) {
        // The angular cameras keep direction, right and up as written (measured: `angle` does
        // not rescale direction as it does for perspective); panoramic has no angle (the
        // manual: "The angle keyword is irrelevant"; measured).
        if (angle && c.angular != "panoramic") {
            if (!(*angle > 0.0 && *angle <= 360.0))
                fail(angle_loc, "camera " + c.angular +
                                    " angle must lie in (0, 360] degrees, got " + shown(*angle));
            c.angular_angle = *angle;
            c.vertical_angle.reset();
        }
        if (has_vertical && c.angular == "spherical") {
            if (!(vertical_angle > 0.0 && vertical_angle <= 360.0))
                fail(vertical_loc,
                     "camera spherical vertical angle must lie in (0, 360] degrees, got " +
                         shown(vertical_angle));
            c.vertical_angle = vertical_angle;
        }
    } else if (angle && c.cylinder != 0 && !other_type) {
        // The cylinder camera spans `angle` around its axis whatever the vectors' lengths
        // (measured; camera_cylinder.h), up to a whole turn for a panorama.
        if (!(*angle > 0.0 && *angle <= 360.0))
            fail(angle_loc,
                 "camera cylinder angle must lie in (0, 360] degrees, got " + shown(*angle));
        c.cylinder_angle = *angle;
    } else if (angle && !other_type) {
        // Perspective, and the orthographic camera's second mode (below): the direction's
        // length that gives the horizontal angle across right.
        if (!(*angle > 0.0 && *angle < 180.0))
            fail(c.loc, "camera angle must lie in (0, 180) degrees, got " + std::to_string(*angle));
        const double d = c.direction.length();
        if (d == 0.0) fail(c.loc, "camera direction is zero");
        c.direction =
            c.direction / d *
            (c.right.length() / (2.0 * std::tan(*angle * 3.14159265358979323846 / 360.0)));
    }
    if (up) c.up = *up;
    if (sky) c.sky = *sky;
    if (location) c.location = *location;
    if (look_at) {
        const double dl = c.direction.length(), ul = c.up.length(), rl = c.right.length();
        const double handed = c.up.cross(c.direction).dot(c.right);
        const Vec3d to = *look_at - c.location;
        if (to.length() == 0.0) fail(c.loc, "camera look_at equals its location");
        const Vec3d d = to.normalized();
        Vec3d r = c.sky.cross(d);
        if (r.length() == 0.0) {
            // Looking along the sky vector (straight down at a floor, a common way to frame a
            // texture sample): the manual says nothing, and POV-Ray 3.7 renders it keeping the
            // direction of `right` (measured: from 6*y looking down with the default camera,
            // +x is on the right and +z at the top; `right -x*4/3` mirrors as usual; the same
            // looking along sky z). up then follows as direction × right, as below.
            r = c.right - d * c.right.dot(d); // its part across the view (not measured)
            if (r.length() == 0.0) {
                unsupported(Token{TokenKind::identifier, "look_at", 0, c.loc},
                            "camera look_at along both the sky and the right vector");
                r = std::abs(d.x) < 0.9 ? Vec3d(1, 0, 0).cross(d) : Vec3d(0, 1, 0).cross(d);
            }
        }
        r.normalize();
        const Vec3d u = d.cross(r);
        c.direction = d * dl;
        // Left-handed only when up × direction points along right: measured, POV-Ray 3.7 also
        // mirrors when the product is 0 (an `up` parallel to the default direction, as in
        // `up <0, 0, 10> sky z` for a camera looking down), not only when it is negative.
        c.right = r * (handed > 0.0 ? rl : -rl);
        c.up = u * ul;
    }
    if (right || up) c.right_or_up_written = true;
    if (look_at) c.look_at = *look_at;
    if (c.orthographic && !other_type && (angle || !c.right_or_up_written) && !c.ortho_sized) {
        // The orthographic camera's second mode (reference manual §3.4.2.2.2): with neither
        // right nor up written, or with angle, it shows the image area the perspective camera
        // of the same vectors shows at the look_at point, so right and up grow by the look_at
        // distance over the direction's length. Measured (80×60 and 800×600, markers at known
        // positions): from -6*z, look_at 0, the view is 8 wide (1.33·6); direction 2*z halves
        // it; angle 60 makes it 2·6·tan 30°; with no look_at written the distance is to
        // POV-Ray's default look_at <0, 0, 1> (7 from -6*z, √53 from <2, 0, -6>), though the
        // view is not turned towards it. With right or up written (and no angle) their lengths
        // are the view, as before.
        const double distance = (c.look_at - c.location).length();
        const double length = c.direction.length();
        if (distance == 0.0 || length == 0.0)
            fail(c.loc, "orthographic camera: its look_at point is its location, so the view "
                        "has no size");
        c.right = c.right * (distance / length);
        c.up = c.up * (distance / length);
        c.ortho_sized = true;
    }
    if (any_transform) {
        c.location = transform_point(transforms, c.location);
        c.direction = transform_vector(transforms, c.direction);
        c.right = transform_vector(transforms, c.right);
        c.up = transform_vector(transforms, c.up);
        c.sky = transform_vector(transforms, c.sky);
    }
    Uses mine = end_item();
    c.uses.insert(c.uses.end(), mine.begin(), mine.end());
    return c;
}

} // namespace glint::pov
