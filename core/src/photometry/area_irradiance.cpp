// Closed-form projected solid angle of polygons (Lambert 1760, with horizon clipping) and disks
// (the same boundary integral, the circle in closed form). area_irradiance.hpp states the formulas.
#include "lightlab/photometry/area_irradiance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lightlab {

namespace {

constexpr double kPi = std::numbers::pi;

/// Θ Γ of the edge a → b seen from the origin: the angle between a and b times the unit normal of
/// the plane through the origin and the edge, i.e. ∫ (p × dp)/|p|² along the straight edge.
/// `edge` = b − a, given separately: a × b = a × (b − a), and computing it from the small edge instead
/// of the two long, nearly parallel vectors keeps its relative accuracy for a small or distant light
/// (the sum of the edge terms is smaller than each term by the light's size over its distance).
Vec3 edgeTerm(const Vec3& a, const Vec3& b, const Vec3& edge) {
    const Vec3 c = glm::cross(a, edge);
    const double s = glm::length(c);
    if (!(s > 0)) return Vec3(0);  // the edge is seen end-on: it subtends no angle
    return (std::atan2(s, glm::dot(a, b)) / s) * c;
}
Vec3 edgeTerm(const Vec3& a, const Vec3& b) { return edgeTerm(a, b, b - a); }

/// ½ Σ Θ_i Γ_i · n for a polygon entirely above the horizon, edges given.
double lambertSum(const std::vector<Vec3>& p, const std::vector<Vec3>& edges, const Vec3& n) {
    Vec3 sum(0);
    for (std::size_t i = 0; i < p.size(); ++i) sum += edgeTerm(p[i], p[(i + 1) % p.size()], edges[i]);
    // After clipping n·ω ≥ 0 over the whole polygon, so the true value is ≥ 0; the sign of the sum
    // only tells the winding as seen from x.
    return 0.5 * std::abs(glm::dot(n, sum));
}

/// Sutherland–Hodgman against the half-space n·p ≥ 0 (the receiver's horizon through the origin).
std::vector<Vec3> clipToHorizon(const std::vector<Vec3>& polygon, const Vec3& n) {
    std::vector<Vec3> out;
    out.reserve(polygon.size() + 2);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec3& a = polygon[i];
        const Vec3& b = polygon[(i + 1) % polygon.size()];
        const double da = glm::dot(n, a), db = glm::dot(n, b);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

/// ∫ over t in [t1, t2] of (1, cos t, sin t) / (A + B cos(t − t0)), A > B ≥ 0, t2 − t1 ≤ 2π.
struct ArcIntegrals {
    double one = 0, cosine = 0, sine = 0;
};

ArcIntegrals arcIntegrals(double A, double B, double t0, double t1, double t2, bool fullCircle) {
    ArcIntegrals r;
    if (B <= 1e-14 * A) {  // x on the disk's axis: the denominator is constant
        r.one = (t2 - t1) / A;
        r.cosine = (std::sin(t2) - std::sin(t1)) / A;
        r.sine = (std::cos(t1) - std::cos(t2)) / A;
        return r;
    }
    const double S = std::sqrt((A - B) * (A + B));
    double j0, jc, js;  // the integrals of 1, cos τ, sin τ over A + B cos τ, τ = t − t0
    if (fullCircle) {
        // Closed forms over a whole period; jc written without the cancellation of (2π − A j0)/B.
        j0 = 2 * kPi / S;
        jc = -2 * kPi * B / (S * (S + A));
        js = 0;
    } else {
        const double k = std::sqrt((A - B) / (A + B));
        // Antiderivative of 1/(A + B cos τ): (2/S) atan(k tan(τ/2)), made continuous across τ = ±π.
        auto G = [&](double tau) {
            const double h = 0.5 * tau;
            const double turns = std::round(h / (2 * kPi));
            const double hr = h - 2 * kPi * turns;
            return (2 / S) * (std::atan2(k * std::sin(hr), std::cos(hr)) + 2 * kPi * turns);
        };
        const double tau1 = t1 - t0, tau2 = t2 - t0;
        j0 = G(tau2) - G(tau1);
        jc = ((tau2 - tau1) - A * j0) / B;
        js = -std::log((A + B * std::cos(tau2)) / (A + B * std::cos(tau1))) / B;
    }
    // Back from τ to t: cos t = cos τ cos t0 − sin τ sin t0, sin t = sin τ cos t0 + cos τ sin t0.
    r.one = j0;
    r.cosine = std::cos(t0) * jc - std::sin(t0) * js;
    r.sine = std::sin(t0) * jc + std::cos(t0) * js;
    return r;
}

}  // namespace

double polygonSolidAngle(const std::vector<Vec3>& p) {
    double omega = 0;
    if (p.size() < 3) return 0;
    auto unit = [](const Vec3& v) { return v / glm::length(v); };
    const Vec3 a = unit(p[0]);
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const Vec3 b = unit(p[i]), c = unit(p[i + 1]);
        const double numerator = std::abs(glm::dot(a, glm::cross(b, c)));
        const double denominator = 1 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a);
        omega += 2 * std::atan2(numerator, denominator);
    }
    return omega;
}

double polygonProjectedSolidAngle(const std::vector<Vec3>& vertices, const Vec3& n) {
    const std::vector<Vec3> visible = clipToHorizon(vertices, n);
    if (visible.size() < 3) return 0;
    std::vector<Vec3> edges(visible.size());
    for (std::size_t i = 0; i < visible.size(); ++i) edges[i] = visible[(i + 1) % visible.size()] - visible[i];
    return lambertSum(visible, edges, n);
}

double diskProjectedSolidAngle(const Vec3& c, const Vec3& m, double R, const Vec3& n) {
    const Vec3 u = anyPerpendicular(m);
    const Vec3 v = glm::cross(m, u);  // u × v = m
    // The receiver's horizon on the circle p(t) = c + R (cos t u + sin t v): n·p = α + β cos(t − tn).
    const double alpha = glm::dot(n, c);
    const double beta = R * std::hypot(glm::dot(n, u), glm::dot(n, v));
    if (beta <= -alpha) return 0;  // the whole disk lies below the horizon
    const bool whole = beta <= alpha;
    double t1 = 0, t2 = 2 * kPi;
    if (!whole) {
        const double tn = std::atan2(glm::dot(n, v), glm::dot(n, u));
        const double delta = std::acos(std::clamp(-alpha / beta, -1.0, 1.0));
        t1 = tn - delta;
        t2 = tn + delta;
    }
    // |p(t)|² = A + B cos(t − t0) and p × p' = R² m + R cos t (c × v) − R sin t (c × u).
    const double A = glm::dot(c, c) + R * R;
    const double B = 2 * R * std::hypot(glm::dot(c, u), glm::dot(c, v));
    const double t0 = std::atan2(glm::dot(c, v), glm::dot(c, u));
    const ArcIntegrals I = arcIntegrals(A, B, t0, t1, t2, whole);
    Vec3 sum = (R * R * I.one) * m + (R * I.cosine) * glm::cross(c, v) - (R * I.sine) * glm::cross(c, u);
    if (!whole) {  // close the boundary along the chord the horizon cuts, from p(t2) back to p(t1)
        auto p = [&](double t) { return c + R * (std::cos(t) * u + std::sin(t) * v); };
        sum += edgeTerm(p(t2), p(t1));
    }
    return 0.5 * std::abs(glm::dot(n, sum));
}

bool seesEmittingSide(const AreaLight& light, const Vec3& x) {
    const double side = glm::dot(light.normal(), x - light.center);
    return light.twoSided ? side != 0 : side > 0;
}

double projectedSolidAngle(const AreaLight& light, const Vec3& x, const Vec3& n) {
    if (!seesEmittingSide(light, x)) return 0;
    const Vec3 c = light.center - x;
    if (light.shape == AreaShape::Disk) return diskProjectedSolidAngle(c, light.normal(), light.radius, n);
    // Vertices relative to x, and the edges straight from the light's own (small) offsets.
    std::vector<Vec3> offsets;
    if (light.shape == AreaShape::Polygon) {
        offsets = light.polygonOffsets;
    } else {
        const Vec3 hu = 0.5 * light.edgeU, hv = 0.5 * light.edgeV;
        offsets = {-hu - hv, hu - hv, hu + hv, -hu + hv};
    }
    std::vector<Vec3> p(offsets.size()), edges(offsets.size());
    bool below = false;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        p[i] = c + offsets[i];
        edges[i] = offsets[(i + 1) % offsets.size()] - offsets[i];
        below |= glm::dot(n, p[i]) < 0;
    }
    return below ? polygonProjectedSolidAngle(p, n) : lambertSum(p, edges, n);
}

}  // namespace lightlab
