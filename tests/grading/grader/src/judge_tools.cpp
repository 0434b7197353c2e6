#include "lightlab_grading/judge_tools.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace lightlab::grading {

// noinline: inlined, GCC 12.2 -O2 drops the rounding of paired lanes (see judge_tools.hpp). The
// edge case "very nearly opposite (|l + e| ≈ 1e-4)" of ex05 fails the solution without it.
[[gnu::noinline]] double f32(double v) { return double(float(v)); }
dvec3 f32(const dvec3& v) { return {f32(v.x), f32(v.y), f32(v.z)}; }

dvec3 unitF32(const dvec3& v) {
    const double length = glm::length(v);
    if (!(length > 0)) throw std::logic_error("a check built a direction of length zero");
    return f32(v / length);
}

dvec3 rotate(const dvec3& v, const dvec3& axis, double degrees) {
    const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
    return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1 - c);
}

dvec3 fromZenith(double degrees) {
    const double a = degrees * M_PI / 180;
    return {std::sin(a), 0, std::cos(a)};
}

void push(std::vector<double>& values, double v) { values.push_back(v); }
void push(std::vector<double>& values, const dvec3& v) {
    values.push_back(v.x);
    values.push_back(v.y);
    values.push_back(v.z);
}

double Unpack::scalar() {
    if (pos_ >= values_.size()) throw std::logic_error("a check read past the end of its case");
    return values_[pos_++];
}

dvec3 Unpack::vec3() {
    const double x = scalar(), y = scalar(), z = scalar();
    return {x, y, z};
}

std::string formatScalar(double v) {
    if (v == 0) return "0";  // also -0
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.7g", v);
    return buffer;
}

std::string formatVec(const dvec3& v) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, its bug 105651) on "(" + a + ...
    std::string s("(");
    s.append(formatScalar(v.x))
        .append(", ")
        .append(formatScalar(v.y))
        .append(", ")
        .append(formatScalar(v.z))
        .append(")");
    return s;
}

std::string formatValues(const std::vector<double>& values) {
    if (values.size() == 1) return formatScalar(values[0]);
    if (values.size() == 3) return formatVec({values[0], values[1], values[2]});
    std::string s = "(";
    for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + formatScalar(values[i]);
    return s + ")";
}

double floatTolerance(double value, double scale) { return 2e-5 * std::abs(value) + 1e-6 * std::abs(scale) + 1e-30; }

double powerTolerance(double b, double p, double db) {
    auto f = [p](double x) {
        if (p == 0) return 1.0;
        return x <= 0 ? 0.0 : std::pow(std::min(x, 1.0), p);
    };
    return std::abs(f(b + db) - f(b - db)) / 2 + 2e-5 * f(b);
}

namespace {

bool within(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& tolerance) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!std::isfinite(a[i]) || !std::isfinite(b[i])) return false;
        if (std::abs(a[i] - b[i]) > tolerance[i]) return false;
    }
    return true;
}

/// A misconception's value that is NaN exactly where the student's is, and close elsewhere: that
/// misconception explains the NaN (e.g. std::pow of an unclamped negative base).
bool sameNonFinitePattern(const std::vector<double>& a, const std::vector<double>& b,
                          const std::vector<double>& tolerance) {
    if (a.size() != b.size()) return false;
    bool anyNonFinite = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const bool fa = std::isfinite(a[i]), fb = std::isfinite(b[i]);
        if (fa != fb) return false;
        if (!fa)
            anyNonFinite = true;
        else if (std::abs(a[i] - b[i]) > tolerance[i])
            return false;
    }
    return anyNonFinite;
}

/// The tolerance of a misconception's value: the reference's, plus float's relative error at the
/// misconception's own magnitude (a wrong formula may give values far larger than the reference,
/// e.g. a base above 1 raised to a large exponent, whose float rounding the reference's tolerance
/// does not cover).
std::vector<double> widened(const std::vector<double>& tolerance, const std::vector<double>& value) {
    std::vector<double> t = tolerance;
    for (std::size_t i = 0; i < t.size() && i < value.size(); ++i)
        if (std::isfinite(value[i])) t[i] += 2e-5 * std::abs(value[i]);
    return t;
}

}  // namespace

Verdict compareOutputs(const std::vector<double>& expected, const std::vector<double>& tolerance,
                       const std::vector<double>& got,
                       const std::function<std::vector<Misconception>()>& misconceptions,
                       const std::string& fallbackHint) {
    Verdict verdict;
    verdict.expected = expected;
    if (got.size() != expected.size()) {
        verdict.hint = "the exercise program returned " + std::to_string(got.size()) + " numbers instead of " +
                       std::to_string(expected.size()) + " (a grader error: please report it)";
        return verdict;
    }
    if (std::any_of(got.begin(), got.end(), [](double v) { return !std::isfinite(v); })) {
        for (const Misconception& m : misconceptions())
            if (sameNonFinitePattern(m.value, got, widened(tolerance, m.value))) {
                verdict.hint = m.hint + " (that gives NaN here)";
                verdict.diagnosed = true;
                return verdict;
            }
        verdict.hint =
            "your result is NaN or infinite. Usual causes: normalizing a zero vector, dividing by a "
            "length or distance of 0, std::pow of a negative base with a fractional exponent, or a "
            "variable that was never initialised";
        return verdict;
    }
    if (within(expected, got, tolerance)) {
        verdict.pass = true;
        return verdict;
    }
    for (const Misconception& m : misconceptions()) {
        if (within(m.value, got, widened(tolerance, m.value)) && !within(m.value, expected, tolerance)) {
            verdict.hint = m.hint;
            verdict.diagnosed = true;
            return verdict;
        }
    }
    verdict.hint = fallbackHint;
    return verdict;
}

std::string ExerciseChecks::describeOutput(const std::vector<double>& values) const { return formatValues(values); }

std::uint64_t Random::next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double Random::uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
double Random::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
int Random::integer(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }
bool Random::chance(double probability) { return uniform() < probability; }

glm::dvec3 Random::unitVector() {
    // Uniform on the sphere: z uniform in [−1, 1], azimuth uniform (Archimedes).
    const double z = uniform(-1, 1), phi = uniform(0, 2 * M_PI), r = std::sqrt(std::max(0.0, 1 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
}

glm::dvec3 Random::inHemisphere(const glm::dvec3& n) {
    const glm::dvec3 v = unitVector();
    return glm::dot(v, n) >= 0 ? v : -v;
}

glm::dvec3 Random::color(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
glm::dvec3 Random::point(double extent) {
    return {uniform(-extent, extent), uniform(-extent, extent), uniform(-extent, extent)};
}

}  // namespace lightlab::grading
