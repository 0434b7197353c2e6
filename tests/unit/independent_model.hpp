#pragma once
// An independent implementation of the local model (E16), written from the formulas alone: its own
// vector type, no GLM, no core code. The unit tests compare core's explained path with it on
// randomised scenes. Keep it naive and obviously right; do not "share" code with core.
#include <cmath>
#include <vector>

namespace independent {

struct V {
    double x, y, z;
};
inline V add(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V sub(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V mul(V a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V unit(V a) { return mul(a, 1.0 / std::sqrt(dot(a, a))); }
inline V hadamard(V a, V b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

enum Kind { Directional, Point, Spot };
struct Light {
    Kind kind;
    V position{0, 0, 0}, direction{0, 0, 1};  // direction: toward the light (directional) / axis (spot)
    V intensity{1, 1, 1};
    double kc = 1, kl = 0, kq = 0;
    double cutoffDeg = 180, exponent = 0;
};
enum Model { Lambert, Phong, BlinnPhong };
struct Input {
    V x, n;  // n unit
    V eye;
    bool infinite;  // eye position, or (infinite) the direction toward the viewer
    V rd, rs;
    double shininess;
    V ambient;
    Model model;
    bool preserveHue;
    std::vector<Light> lights;
};
struct Output {
    V total, display;
    std::vector<V> diffuse, specular;
};

/// Deliberately wrong variants of the model: test_mutations.cpp checks that the comparison with
/// core catches each one (so the agreement test above could fail).
enum class Mutation {
    None,
    NoClampOfNdotL,
    ReflectionSignFlipped,
    HalfVectorNotNormalised,
    SpotWithoutCutoff,
    AttenuationWithoutSquare,
    SpecularFromBehind,
    AmbientWithoutRd,
    SwappedColors
};

inline Output shade(const Input& in, Mutation m = Mutation::None) {
    Output out;
    const V e = in.infinite ? unit(in.eye) : unit(sub(in.eye, in.x));
    V sum = m == Mutation::AmbientWithoutRd ? in.ambient : hadamard(in.rd, in.ambient);
    for (const Light& L : in.lights) {
        V l;
        double f = 1;
        if (L.kind == Directional) {
            l = unit(L.direction);
        } else {
            const V d = sub(L.position, in.x);
            const double dist = std::sqrt(dot(d, d));
            l = mul(d, 1 / dist);
            f = 1 / (L.kc + L.kl * dist + L.kq * (m == Mutation::AttenuationWithoutSquare ? dist : dist * dist));
            if (L.kind == Spot) {
                const double cosAlpha = dot(unit(L.direction), mul(l, -1));
                const double cosCut = std::cos(L.cutoffDeg * M_PI / 180);
                const bool outside = cosAlpha < cosCut && m != Mutation::SpotWithoutCutoff;
                f *= outside ? 0.0 : std::pow(std::max(0.0, cosAlpha), L.exponent);
            }
        }
        const double nl = dot(in.n, l);
        const V rd = m == Mutation::SwappedColors ? in.rs : in.rd, rs = m == Mutation::SwappedColors ? in.rd : in.rs;
        const double lit = m == Mutation::NoClampOfNdotL ? nl : std::max(0.0, nl);
        const V diffuse = mul(hadamard(L.intensity, rd), lit * f);
        const bool front = nl > 0 || m == Mutation::SpecularFromBehind;
        double s = 0;
        if (front && in.model == Phong) {
            V r = sub(mul(in.n, 2 * nl), l);
            if (m == Mutation::ReflectionSignFlipped) r = sub(l, mul(in.n, 2 * nl));
            s = std::pow(std::max(0.0, dot(r, e)), in.shininess);
        } else if (front && in.model == BlinnPhong) {
            const V h = m == Mutation::HalfVectorNotNormalised ? mul(add(l, e), 0.5) : unit(add(l, e));
            s = std::pow(std::max(0.0, dot(in.n, h)), in.shininess);
        }
        const V specular = mul(hadamard(L.intensity, rs), s * f);
        out.diffuse.push_back(diffuse);
        out.specular.push_back(specular);
        sum = add(sum, add(diffuse, specular));
    }
    out.total = sum;
    V d{std::max(0.0, sum.x), std::max(0.0, sum.y), std::max(0.0, sum.z)};
    if (in.preserveHue) {
        const double m = std::max({d.x, d.y, d.z});
        if (m > 1) d = mul(d, 1 / m);
    } else {
        d = {std::min(1.0, d.x), std::min(1.0, d.y), std::min(1.0, d.z)};
    }
    out.display = d;
    return out;
}

}  // namespace independent
