// The named variants of the fast path and the environment variables of the registered shader.
#include "lightlab/fast/fast_options.hpp"

#include <cstdlib>

#include "lightlab/errors.hpp"
#include "lightlab/fast/simd_targets.hpp"

namespace lightlab::fast {

namespace {

struct NamedVariant {
    const char* name;
    Approximations approx;
};

Approximations make(bool rsqrt, bool poly, bool schlick, bool constantEye) {
    Approximations a;
    a.rsqrtNewton = rsqrt;
    a.polynomialPow = poly;
    a.schlickSpecular = schlick;
    a.constantEye = constantEye;
    return a;
}

const NamedVariant kVariants[] = {
    {"exact", make(false, false, false, false)},     {"rsqrt", make(true, false, false, false)},
    {"fast-pow", make(false, true, false, false)},   {"schlick", make(false, false, true, false)},
    {"constant-h", make(false, false, false, true)}, {"rsqrt+fast-pow", make(true, true, false, false)},
};

}  // namespace

std::vector<std::string> variantNames() {
    std::vector<std::string> names;
    for (const auto& v : kVariants) names.emplace_back(v.name);
    return names;
}

std::optional<Approximations> parseVariant(std::string_view name) {
    for (const auto& v : kVariants)
        if (name == v.name) return v.approx;
    return std::nullopt;
}

std::string variantName(const Approximations& a) {
    for (const auto& v : kVariants)
        if (v.approx == a) return v.name;
    std::string name;
    auto add = [&](bool on, const char* part) {
        if (!on) return;
        if (!name.empty()) name += '+';
        name += part;
    };
    add(a.rsqrtNewton, "rsqrt");
    add(a.polynomialPow, "fast-pow");
    add(a.schlickSpecular, "schlick");
    add(a.constantEye, "constant-h");
    return name.empty() ? "exact" : name;
}

FastOptions optionsFromEnvironment() {
    FastOptions options;
    if (const char* variant = std::getenv("LIGHTLAB_FAST_VARIANT"); variant && *variant) {
        const auto approx = parseVariant(variant);
        if (!approx) {
            std::string known;
            for (const auto& n : variantNames()) {
                if (!known.empty()) known += ", ";
                known += n;
            }
            throw InputError(
                "environment", "LIGHTLAB_FAST_VARIANT",
                std::string("'").append(variant).append("' is not a variant, expected one of ").append(known));
        }
        options.approx = *approx;
    }
    if (const char* simd = std::getenv("LIGHTLAB_SIMD"); simd && *simd) {
        resolveSimdTarget(simd);  // throws for an unknown name
        options.simdTarget = simd;
    }
    return options;
}

}  // namespace lightlab::fast
