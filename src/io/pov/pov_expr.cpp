// Float, vector, colour and string expressions (reference §3.3.1.5 – §3.3.1.9): operators,
// POV-Ray's promotion of floats to vectors and colours, built-in identifiers and functions.
#include "glint/geometry/transform.h"
#include "pov_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace glint::pov {

namespace {

constexpr double k_epsilon = 1e-10; // POV-Ray's `=` compares |A − B| < EPSILON (§3.3.1.5.3)

bool is_number_like(const Value& v) {
    return std::holds_alternative<double>(v) || std::holds_alternative<Vector>(v);
}

Vector promote(const Value& v, int size) {
    if (auto f = std::get_if<double>(&v)) {
        Vector r;
        r.size = size;
        for (int i = 0; i < size; ++i) r.c[i] = *f;
        return r;
    }
    return std::get<Vector>(v);
}

// A binary operator on floats, or component-wise on vectors (a float is promoted to the
// vector's size; of two vectors the shorter is padded with zeros).
template <typename Op> Value arithmetic(const Value& a, const Value& b, Op op) {
    if (std::holds_alternative<double>(a) && std::holds_alternative<double>(b))
        return op(std::get<double>(a), std::get<double>(b));
    const int size = std::max(std::holds_alternative<Vector>(a) ? std::get<Vector>(a).size : 0,
                              std::holds_alternative<Vector>(b) ? std::get<Vector>(b).size : 0);
    const Vector va = promote(a, size), vb = promote(b, size);
    Vector r;
    r.size = size;
    r.color = va.color || vb.color;
    for (int i = 0; i < size; ++i) r.c[i] = op(va.c[i], vb.c[i]);
    return r;
}

double srgb_decode(double v) {
    // IEC 61966-2-1 sRGB transfer function, as POV-Ray 3.7's `srgb` keywords apply it.
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

Vector unit(int size, int axis) {
    Vector v;
    v.size = size;
    v.c[axis] = 1.0;
    return v;
}

std::string format_float(double a, int length, int precision) {
    char buf[128];
    if (precision < 0)
        std::snprintf(buf, sizeof buf, "%*f", 0, a);
    else
        std::snprintf(buf, sizeof buf, "%.*f", std::min(precision, 40), a);
    std::string s = buf;
    const std::size_t width = static_cast<std::size_t>(std::min(std::abs(length), 100));
    if (s.size() < width) {
        if (length < 0) {
            const bool negative = !s.empty() && s[0] == '-';
            s.insert(negative ? 1 : 0, width - s.size(), '0');
        } else {
            s.insert(0, width - s.size(), ' ');
        }
    }
    return s;
}

} // namespace

Value Reader::expression(bool relational) {
    const Nesting guard(*this, peek().loc);
    Value c = logical(relational);
    if (relational && peek_operator().is("?")) {
        const Token q = next();
        if (!std::holds_alternative<double>(c))
            fail(q.loc, "the condition of '?' must be a float, got " + type_name(c));
        Value a = expression(true);
        expect(":", "in the conditional expression");
        Value b = expression(true);
        return std::get<double>(c) != 0.0 ? a : b;
    }
    return c;
}

Value Reader::logical(bool relational) {
    Value a = relation(relational);
    while (relational && (peek_operator().is("&") || peek_operator().is("|"))) {
        const Token op = next();
        Value b = relation(relational);
        if (!std::holds_alternative<double>(a) || !std::holds_alternative<double>(b))
            fail(op.loc, "'" + op.text + "' needs floats");
        const bool x = std::get<double>(a) != 0.0, y = std::get<double>(b) != 0.0;
        a = (op.text == "&" ? (x && y) : (x || y)) ? 1.0 : 0.0;
    }
    return a;
}

Value Reader::relation(bool relational) {
    Value a = additive();
    while (relational &&
           (peek_operator().is("<") || peek_operator().is(">") || peek_operator().is("<=") ||
            peek_operator().is(">=") || peek_operator().is("=") || peek_operator().is("!="))) {
        const Token op = next();
        Value b = additive();
        int cmp = 0;
        if (std::holds_alternative<std::string>(a) && std::holds_alternative<std::string>(b)) {
            cmp = std::get<std::string>(a).compare(std::get<std::string>(b));
        } else if (std::holds_alternative<double>(a) && std::holds_alternative<double>(b)) {
            const double d = std::get<double>(a) - std::get<double>(b);
            cmp = std::abs(d) < k_epsilon ? 0 : (d < 0 ? -1 : 1);
        } else {
            fail(op.loc, "'" + op.text + "' compares two floats or two strings, got " +
                             type_name(a) + " and " + type_name(b));
        }
        bool r = false;
        if (op.text == "<") r = cmp < 0;
        if (op.text == ">") r = cmp > 0;
        if (op.text == "<=") r = cmp <= 0;
        if (op.text == ">=") r = cmp >= 0;
        if (op.text == "=") r = cmp == 0;
        if (op.text == "!=") r = cmp != 0;
        a = r ? 1.0 : 0.0;
    }
    return a;
}

Value Reader::additive() {
    Value a = multiplicative();
    while (peek_operator().is("+") || peek_operator().is("-")) {
        const Token op = next();
        Value b = multiplicative();
        if (!is_number_like(a) || !is_number_like(b))
            fail(op.loc, "'" + op.text + "' needs floats, vectors or colours, got " + type_name(a) +
                             " and " + type_name(b));
        a = op.text == "+" ? arithmetic(a, b, [](double x, double y) { return x + y; })
                           : arithmetic(a, b, [](double x, double y) { return x - y; });
    }
    return a;
}

Value Reader::multiplicative() {
    Value a = unary();
    while (peek_operator().is("*") || peek_operator().is("/")) {
        const Token op = next();
        Value b = unary();
        if (!is_number_like(a) || !is_number_like(b))
            fail(op.loc, "'" + op.text + "' needs floats, vectors or colours, got " + type_name(a) +
                             " and " + type_name(b));
        a = op.text == "*" ? arithmetic(a, b, [](double x, double y) { return x * y; })
                           : arithmetic(a, b, [](double x, double y) { return x / y; });
    }
    return a;
}

Value Reader::unary() {
    if (peek().is("-") || peek().is("+") || peek().is("!")) {
        const Token op = next();
        const Nesting guard(*this, op.loc);
        Value v = unary();
        if (!is_number_like(v)) fail(op.loc, "'" + op.text + "' needs a float or vector");
        if (op.text == "+") return v;
        if (op.text == "!") {
            if (!std::holds_alternative<double>(v)) fail(op.loc, "'!' needs a float");
            return std::get<double>(v) == 0.0 ? 1.0 : 0.0;
        }
        return arithmetic(0.0, v, [](double, double y) { return -y; });
    }
    return postfix(primary());
}

Value Reader::postfix(Value v) {
    for (;;) {
        if (peek_operator().is(".")) {
            const Token dot = next();
            const Token m = next();
            // A float is promoted to a vector first, so F.x is F.
            if (auto f = std::get_if<double>(&v)) v = promote(*f, 5);
            if (!std::holds_alternative<Vector>(v))
                fail(dot.loc, "'." + m.text + "' needs a vector or colour, got " + type_name(v));
            const Vector& vec = std::get<Vector>(v);
            static const std::pair<const char*, int> members[] = {
                {"x", 0}, {"u", 0},    {"red", 0}, {"y", 1},      {"v", 1},       {"green", 1},
                {"z", 2}, {"blue", 2}, {"t", 3},   {"filter", 3}, {"transmit", 4}};
            int index = -1;
            for (const auto& [name, i] : members)
                if (m.text == name) index = i;
            if (m.text == "gray" || m.text == "grey") {
                v = 0.297 * vec.c[0] + 0.589 * vec.c[1] + 0.114 * vec.c[2];
                continue;
            }
            if (index < 0) fail(m.loc, "unknown vector member '." + m.text + "'");
            if (index >= vec.size && !vec.color)
                fail(m.loc,
                     "'." + m.text + "' of a " + std::to_string(vec.size) + "-component vector");
            v = vec.c[index];
        } else if (peek_operator().is("[") && std::holds_alternative<std::shared_ptr<Array>>(v)) {
            const Token open = next();
            const Array& a = *std::get<std::shared_ptr<Array>>(v);
            std::size_t flat = 0;
            for (std::size_t k = 0; k < a.dims.size(); ++k) {
                if (k > 0) expect("[", "for the next array index");
                const int i = static_cast<int>(std::floor(number() + 1e-9));
                expect("]", "after the array index");
                if (i < 0 || i >= a.dims[k])
                    fail(open.loc, "array index " + std::to_string(i) + " out of range (size " +
                                       std::to_string(a.dims[k]) + ")");
                flat = flat * a.dims[k] + i;
            }
            if (std::holds_alternative<std::monostate>(a.items[flat]))
                fail(open.loc, "array element used before it was given a value");
            v = a.items[flat];
        } else {
            return v;
        }
    }
}

Vector Reader::vector_literal(const Token& open) {
    Vector v;
    v.size = 0;
    for (;;) {
        if (v.size == 5) fail(open.loc, "a vector has at most 5 components");
        Value c = expression(false);
        auto f = std::get_if<double>(&c);
        if (!f) fail(open.loc, "vector components must be floats, got " + type_name(c));
        v.c[v.size++] = *f;
        // Commas between components may be left out (`< -1 0 0 >` in woods.inc).
        if (peek().is(">")) {
            next();
            break;
        }
        if (peek().is(",")) {
            next();
            if (peek().is(">")) { // a trailing comma: <1, 2, 3,>
                next();
                break;
            }
        }
    }
    if (v.size < 2) fail(open.loc, "a vector needs at least 2 components");
    return v;
}

Value Reader::primary() {
    const Token t = next();
    switch (t.kind) {
    case TokenKind::number:
        return t.number;
    case TokenKind::string:
        return t.text;
    case TokenKind::punct:
        if (t.is("(")) {
            Value v = expression(true);
            expect(")", "to close '('");
            return v;
        }
        if (t.is("<")) return vector_literal(t);
        fail(t.loc, "expected a value, got " + t.describe());
    case TokenKind::end:
        fail(t.loc, "expected a value, got the end of the file");
    case TokenKind::directive:
        fail(t.loc, "expected a value, got " + t.describe());
    case TokenKind::identifier:
        break;
    }
    const std::string& w = t.text;
    if (Symbol* s = find(w)) {
        if (std::holds_alternative<std::shared_ptr<const Object>>(s->value) && peek().is("(")) {
            // A declared function or spline called: glint does not evaluate them.
            unsupported(t, "user-defined function or spline");
            int depth = 0;
            do {
                const Token x = next();
                if (x.kind == TokenKind::end) fail(t.loc, "'(' is not closed");
                depth += x.is("(") ? 1 : x.is(")") ? -1 : 0;
            } while (depth > 0);
            return 0.0;
        }
        return s->value;
    }
    if (w == "x") return unit(3, 0);
    if (w == "y") return unit(3, 1);
    if (w == "z") return unit(3, 2);
    if (w == "t") return unit(4, 3);
    if (w == "u") return unit(2, 0);
    if (w == "v") return unit(2, 1);
    if (w == "pi") return 3.14159265358979323846;
    if (w == "tau") return 2.0 * 3.14159265358979323846;
    if (w == "true" || w == "yes" || w == "on") return 1.0;
    if (w == "false" || w == "no" || w == "off") return 0.0;
    if (w == "version") return m_scene.version;
    if (w == "clock" || w == "clock_delta" || w == "clock_on" || w == "frame_number" ||
        w == "initial_frame" || w == "final_frame" || w == "initial_clock" || w == "final_clock") {
        const PovOptions& o = m_options;
        const double frames = o.final_frame - o.initial_frame;
        const double clock_span = o.final_clock - o.initial_clock;
        if (w == "clock") {
            m_scene.uses_clock = true;
            return frames != 0.0
                       ? o.initial_clock + (o.frame - o.initial_frame) * clock_span / frames
                       : o.initial_clock;
        }
        if (w == "clock_delta") return frames != 0.0 ? clock_span / frames : 0.0;
        if (w == "clock_on") return frames != 0.0 ? 1.0 : 0.0;
        if (w == "frame_number") {
            m_scene.uses_clock = true;
            return o.frame;
        }
        if (w == "initial_frame") return o.initial_frame;
        if (w == "final_frame") return o.final_frame;
        if (w == "initial_clock") return o.initial_clock;
        return o.final_clock;
    }
    if (w == "image_width") return static_cast<double>(m_options.width);
    if (w == "image_height") return static_cast<double>(m_options.height);
    if (w == "rgb" || w == "rgbf" || w == "rgbt" || w == "rgbft" || w == "srgb" || w == "srgbf" ||
        w == "srgbt" || w == "srgbft" || w == "color" || w == "colour" || w == "red" ||
        w == "green" || w == "blue" || w == "filter" || w == "transmit" || w == "gray" ||
        w == "grey") {
        push_back(t);
        return color();
    }
    if (peek().is("(")) return call(t);
    if (w == "array") fail(t.loc, "an array can only be the value of a #declare or #local");
    fail(t.loc, "undeclared identifier '" + w + "'");
}

Vector as_color(const Value& v) {
    Vector c;
    c.size = 5;
    c.color = true;
    if (auto f = std::get_if<double>(&v)) {
        c.c = {*f, *f, *f, 0.0, 0.0};
    } else if (auto vec = std::get_if<Vector>(&v)) {
        if (vec->color)
            c = *vec;
        else
            c.c = {vec->c[0], vec->c[1], vec->size > 2 ? vec->c[2] : 0.0,
                   vec->size > 3 ? vec->c[3] : 0.0, vec->size > 4 ? vec->c[4] : 0.0};
        c.size = 5;
        c.color = true;
    }
    return c;
}

Vector Reader::color() {
    Vector c;
    c.size = 5;
    c.color = true;
    bool any = false;
    if (peek().is_word("color") || peek().is_word("colour")) next();
    for (;;) {
        const Token& p = peek_operator();
        const std::string w = p.kind == TokenKind::identifier ? p.text : "";
        int comps = 0;
        bool srgb = false;
        if (w == "rgb" || w == "srgb") comps = 3;
        if (w == "rgbf" || w == "rgbt" || w == "srgbf" || w == "srgbt") comps = 4;
        if (w == "rgbft" || w == "srgbft") comps = 5;
        srgb = w.rfind("srgb", 0) == 0;
        // A second colour vector starts the next colour: `checker rgb 0.8 rgb 0.5` is two
        // colours without a comma (measured: POV-Ray 3.7 renders both), where modifiers such
        // as `filter` still belong to this one.
        if (comps && any) return c;
        if (comps) {
            const Token k = next();
            Value v = additive();
            if (!is_number_like(v)) fail(k.loc, "'" + w + "' needs a float or vector");
            Vector in = promote(v, 5);
            if (std::holds_alternative<double>(v)) {
                // A float fills every component the keyword names: `rgbt 1` is <1, 1, 1, 1>,
                // fully transmitting (measured: POV-Ray 3.7 shows the background through
                // `pigment { rgbt 1 }`); `rgb 1` has no filter or transmit.
                if (comps == 3) in.c[3] = in.c[4] = 0.0;
            } else if (in.size < comps && !in.color) {
                fail(k.loc, "'" + w + "' needs a vector of " + std::to_string(comps) +
                                " components, got " + std::to_string(in.size));
            }
            c.c = {in.c[0], in.c[1], in.c[2], 0.0, 0.0};
            if (w == "rgbf" || w == "srgbf") c.c[3] = in.c[3];
            if (w == "rgbt" || w == "srgbt") c.c[4] = in.c[3];
            if (comps == 5) c.c[3] = in.c[3], c.c[4] = in.c[4];
            if (srgb)
                for (int i = 0; i < 3; ++i) c.c[i] = srgb_decode(c.c[i]);
            any = true;
            continue;
        }
        int index = -1;
        if (w == "red") index = 0;
        if (w == "green") index = 1;
        if (w == "blue") index = 2;
        if (w == "filter") index = 3;
        if (w == "transmit") index = 4;
        if (index >= 0) {
            next();
            c.c[index] = number();
            any = true;
            continue;
        }
        if (w == "gray" || w == "grey") {
            next();
            const double g = number();
            c.c[0] = c.c[1] = c.c[2] = g;
            any = true;
            continue;
        }
        if (any) return c;
        // A colour identifier or an expression of colours.
        const Token at = peek();
        Value v = expression(false);
        if (auto f = std::get_if<double>(&v)) {
            c.c = {*f, *f, *f, 0.0, 0.0};
        } else if (auto vec = std::get_if<Vector>(&v)) {
            if (vec->color) {
                c = *vec;
            } else {
                c.c = {vec->c[0], vec->c[1], vec->size > 2 ? vec->c[2] : 0.0,
                       vec->size > 3 ? vec->c[3] : 0.0, vec->size > 4 ? vec->c[4] : 0.0};
            }
        } else {
            fail(at.loc, "expected a colour, got " + type_name(v));
        }
        c.size = 5;
        c.color = true;
        any = true;
    }
}

double Reader::number() {
    const Token at = peek();
    Value v = expression(false);
    if (auto f = std::get_if<double>(&v)) return *f;
    fail(at.loc, "expected a float, got " + type_name(v));
}

double Reader::full_number() {
    const Token at = peek();
    Value v = expression(true);
    if (auto f = std::get_if<double>(&v)) return *f;
    fail(at.loc, "expected a float, got " + type_name(v));
}

Vec3d Reader::vec3() {
    const Token at = peek();
    Value v = expression(false);
    if (auto f = std::get_if<double>(&v)) return Vec3d(*f, *f, *f);
    if (auto vec = std::get_if<Vector>(&v)) return Vec3d(vec->c[0], vec->c[1], vec->c[2]);
    fail(at.loc, "expected a vector, got " + type_name(v));
}

std::string Reader::string_expr() {
    const Token at = peek();
    Value v = expression(false);
    if (auto s = std::get_if<std::string>(&v)) return *s;
    fail(at.loc, "expected a string, got " + type_name(v));
}

Value Reader::call(const Token& name) {
    const std::string& f = name.text;
    expect("(", "after the function name");
    std::vector<Value> args;
    auto arg_value = [this]() { return expression(true); };
    if (f == "defined") {
        const bool defined = defined_reference();
        expect(")", "after defined's identifier");
        return defined ? 1.0 : 0.0;
    }
    if (!peek().is(")")) {
        args.push_back(arg_value());
        while (peek().is(",")) {
            next();
            args.push_back(arg_value());
        }
    }
    expect(")", ("after the arguments of " + f).c_str());
    auto need = [&](std::size_t lo, std::size_t hi) {
        if (args.size() < lo || args.size() > hi)
            fail(name.loc, f + " takes " +
                               (lo == hi ? std::to_string(lo)
                                         : std::to_string(lo) + " to " + std::to_string(hi)) +
                               " arguments, got " + std::to_string(args.size()));
    };
    auto num = [&](std::size_t i) {
        auto v = std::get_if<double>(&args[i]);
        if (!v)
            fail(name.loc, f + ": argument " + std::to_string(i + 1) + " must be a float, got " +
                               type_name(args[i]));
        return *v;
    };
    auto vec = [&](std::size_t i) {
        if (auto v = std::get_if<double>(&args[i])) return Vec3d(*v, *v, *v);
        auto v = std::get_if<Vector>(&args[i]);
        if (!v) fail(name.loc, f + ": argument " + std::to_string(i + 1) + " must be a vector");
        return Vec3d(v->c[0], v->c[1], v->c[2]);
    };
    auto str = [&](std::size_t i) {
        auto v = std::get_if<std::string>(&args[i]);
        if (!v) fail(name.loc, f + ": argument " + std::to_string(i + 1) + " must be a string");
        return *v;
    };
    auto out = [](const Vec3d& v) {
        Vector r;
        r.c = {v.x, v.y, v.z, 0.0, 0.0};
        return r;
    };
    using Fn = double (*)(double);
    static const std::pair<const char*, Fn> unary_fns[] = {
        {"abs", [](double a) { return std::abs(a); }},
        {"acos", [](double a) { return std::acos(a); }},
        {"acosh", [](double a) { return std::acosh(a); }},
        {"asin", [](double a) { return std::asin(a); }},
        {"asinh", [](double a) { return std::asinh(a); }},
        {"atan", [](double a) { return std::atan(a); }},
        {"atanh", [](double a) { return std::atanh(a); }},
        {"ceil", [](double a) { return std::ceil(a); }},
        {"cos", [](double a) { return std::cos(a); }},
        {"cosh", [](double a) { return std::cosh(a); }},
        {"degrees", [](double a) { return a * 180.0 / 3.14159265358979323846; }},
        {"exp", [](double a) { return std::exp(a); }},
        {"floor", [](double a) { return std::floor(a); }},
        {"int", [](double a) { return std::trunc(a); }},
        {"ln", [](double a) { return std::log(a); }},
        {"log", [](double a) { return std::log10(a); }},
        {"radians", [](double a) { return a * 3.14159265358979323846 / 180.0; }},
        {"sin", [](double a) { return std::sin(a); }},
        {"sinh", [](double a) { return std::sinh(a); }},
        {"sqrt", [](double a) { return std::sqrt(a); }},
        {"tan", [](double a) { return std::tan(a); }},
        {"tanh", [](double a) { return std::tanh(a); }},
    };
    for (const auto& [n, fn] : unary_fns)
        if (f == n) {
            need(1, 1);
            return fn(num(0));
        }
    if (f == "atan2") return need(2, 2), std::atan2(num(0), num(1));
    if (f == "pow") return need(2, 2), std::pow(num(0), num(1));
    if (f == "mod") return need(2, 2), std::fmod(num(0), num(1)); // ((A/B) − int(A/B))·B
    if (f == "div") return need(2, 2), std::trunc(num(0) / num(1));
    if (f == "min" || f == "max") {
        need(1, 1000);
        double r = num(0);
        for (std::size_t i = 1; i < args.size(); ++i)
            r = f == "min" ? std::min(r, num(i)) : std::max(r, num(i));
        return r;
    }
    if (f == "select") {
        need(3, 4);
        const double a = num(0);
        if (args.size() == 3) return a < 0 ? args[1] : args[2];
        return a < 0 ? args[1] : (a == 0 ? args[2] : args[3]);
    }
    if (f == "vlength") return need(1, 1), vec(0).length();
    if (f == "vdot") return need(2, 2), vec(0).dot(vec(1));
    if (f == "vcross") return need(2, 2), Value(out(vec(0).cross(vec(1))));
    if (f == "vnormalize") {
        need(1, 1);
        const Vec3d v = vec(0);
        // POV-Ray leaves a zero vector as it is.
        return out(v.length() == 0.0 ? v : v / v.length());
    }
    if (f == "vrotate") {
        // Rotations about x, then y, then z, as `rotate` applies them.
        need(2, 2);
        const Vec3d r = vec(1);
        const Mat4d m = rotation(Vec3d(1, 0, 0), r.x) * rotation(Vec3d(0, 1, 0), r.y) *
                        rotation(Vec3d(0, 0, 1), r.z);
        return out(transform_vector(m, vec(0)));
    }
    if (f == "vaxis_rotate") {
        need(3, 3);
        return out(transform_vector(rotation(vec(1), num(2)), vec(0)));
    }
    if (f == "strlen") return need(1, 1), static_cast<double>(str(0).size());
    if (f == "strcmp") return need(2, 2), static_cast<double>(str(0).compare(str(1)));
    if (f == "asc")
        return need(1, 1), str(0).empty() ? 0.0 : double(static_cast<unsigned char>(str(0)[0]));
    if (f == "val") return need(1, 1), std::strtod(str(0).c_str(), nullptr);
    if (f == "file_exists") {
        need(1, 1);
        std::error_code ec;
        const std::string s = str(0);
        if (m_file_table.written(s)) return 1.0; // written by this parse, in memory
        namespace fs = std::filesystem;
        if (fs::exists(fs::path(m_frames.front().file->path).parent_path() / s, ec)) return 1.0;
        for (const std::string& l : m_options.library_paths)
            if (fs::exists(fs::path(l) / s, ec)) return 1.0;
        return 0.0;
    }
    if (f == "concat") {
        std::string r;
        for (std::size_t i = 0; i < args.size(); ++i) r += str(i);
        return r;
    }
    if (f == "str") return need(3, 3), format_float(num(0), int(num(1)), int(num(2)));
    if (f == "chr") return need(1, 1), std::string(1, static_cast<char>(int(num(0))));
    if (f == "substr") {
        need(3, 3);
        const std::string s = str(0);
        const long p = long(num(1)), l = long(num(2));
        if (p < 1 || l < 0 || std::size_t(p - 1 + l) > s.size())
            fail(name.loc, "substr: position and length outside the string");
        return s.substr(std::size_t(p - 1), std::size_t(l));
    }
    if (f == "strupr" || f == "strlwr") {
        need(1, 1);
        std::string s = str(0);
        for (char& c : s)
            c = static_cast<char>(f == "strupr" ? std::toupper(static_cast<unsigned char>(c))
                                                : std::tolower(static_cast<unsigned char>(c)));
        return s;
    }
    if (f == "vstr") {
        need(5, 5);
        const int n = std::clamp(int(num(0)), 1, 5);
        const Vector v = promote(args[1], 5);
        std::string r;
        for (int i = 0; i < n; ++i)
            r += (i ? str(2) : "") + format_float(v.c[i], int(num(3)), int(num(4)));
        return r;
    }
    if (f == "dimensions" || f == "dimension_size") {
        auto a = std::get_if<std::shared_ptr<Array>>(&args.at(0));
        if (!a) fail(name.loc, f + " needs an array");
        if (f == "dimensions") return static_cast<double>((*a)->dims.size());
        need(2, 2);
        const int d = int(num(1));
        if (d < 1 || d > int((*a)->dims.size())) return 0.0;
        return static_cast<double>((*a)->dims[d - 1]);
    }
    if (f == "seed") {
        // POV-Ray 3.7's generator, measured with #debug (docs/povray-import.md "Random
        // numbers"): the state is the seed as a 32-bit integer, truncated towards zero; a seed
        // outside [-2^31, 2^31) (or not a number) gives 2^31, as x86's float-to-int conversion
        // does (seed(1e10), seed(2^31) and seed(-2^31 - 1) all start like seed(2^31)).
        need(1, 1);
        const double v = num(0);
        const std::uint32_t state = v >= -2147483648.0 && v < 2147483648.0
                                        ? static_cast<std::uint32_t>(static_cast<std::int32_t>(v))
                                        : 2147483648u;
        m_streams.push_back(state);
        return static_cast<double>(m_streams.size());
    }
    if (f == "rand") {
        need(1, 1);
        const long i = long(num(0));
        if (i < 1 || std::size_t(i) > m_streams.size())
            fail(name.loc, "rand: the stream was not made by seed()");
        // A linear congruential generator (Knuth, TAOCP vol. 2, §3.2.1) modulo 2^32 with
        // multiplier 1812433253 and increment 12345, the new state over 2^32 - 1: found by
        // printing POV-Ray's values (seed(0) gives 12345/(2^32 - 1) first, and seed(12345) then
        // continues seed(0)'s sequence), and checked to 16 digits on 20 values from 13 seeds.
        std::uint64_t& state = m_streams[std::size_t(i - 1)];
        state = (1812433253ull * state + 12345ull) & 0xFFFFFFFFull;
        return static_cast<double>(state) / 4294967295.0;
    }
    if (f == "inside" || f == "min_extent" || f == "max_extent" || f == "trace" ||
        f == "vturbulence" || f == "datetime" || f == "now" || f == "bitwise_and" ||
        f == "bitwise_or" || f == "bitwise_xor") {
        unsupported(name, f + "()");
        return 0.0;
    }
    fail(name.loc, "unknown function '" + f + "'");
}

} // namespace glint::pov
