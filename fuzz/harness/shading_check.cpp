// fuzz_shading's property: the explained path on arbitrary finite floats (fuzz_checks.hpp).
// The claim checked is docs/numerics.md's: for every finite input -- not only what scene files allow,
// also what code can construct (negative colours, any exponent, any cutoff, kc = kl = kq = 0) -- every
// number of the result is finite, the factors lie in their ranges and the vectors are unit.
#include <cmath>
#include <cstdio>
#include <string>

#include "byte_reader.hpp"
#include "fuzz_checks.hpp"
#include "lightlab/display.hpp"
#include "lightlab/shade_explained.hpp"

namespace fuzzcheck {

using namespace lightlab;

namespace {

[[noreturn]] void fail(const std::string& what) { throw Violation(what); }

Vec3 vec(ByteReader& in) { return Vec3(in.finiteFloat(), in.finiteFloat(), in.finiteFloat()); }
Color color(ByteReader& in) { return Color(in.finiteFloat(), in.finiteFloat(), in.finiteFloat()); }
Attenuation attenuation(ByteReader& in) { return {in.finiteFloat(), in.finiteFloat(), in.finiteFloat()}; }

Light readLight(ByteReader& in) {
    switch (in.choice(5)) {
        case 0: {
            DirectionalLight d;
            d.direction = vec(in);
            d.intensity = color(in);
            return {"directional", d, true, {}};
        }
        case 1: {
            PointLight p;
            p.position = vec(in);
            p.intensity = color(in);
            p.attenuation = attenuation(in);
            return {"point", p, true, {}};
        }
        case 2: {
            SpotLight s;
            s.position = vec(in);
            s.axis = vec(in);
            s.cutoffDeg = in.finiteFloat();
            s.exponent = in.finiteFloat();
            s.intensity = color(in);
            s.attenuation = attenuation(in);
            return {"spot", s, true, {}};
        }
        case 3: {
            GoniometricLight g;
            g.position = vec(in);
            g.axis = normalizeOr(vec(in), Vec3(0, -1, 0));
            g.phiZero = normalizeOr(glm::cross(g.axis, anyPerpendicular(g.axis)), anyPerpendicular(g.axis));
            g.intensity = color(in);
            g.attenuation = attenuation(in);
            // A small valid table: ascending angles, values ≥ 0 (what the readers guarantee).
            const int nTheta = 1 + in.choice(4), nPhi = 1 + in.choice(3);
            for (int i = 0; i < nTheta; ++i) g.table.thetaDeg.push_back(nTheta == 1 ? 0.0 : 180.0 * i / (nTheta - 1));
            for (int i = 0; i < nPhi; ++i) g.table.phiDeg.push_back(nPhi == 1 ? 0.0 : 360.0 * i / (nPhi - 1));
            for (int i = 0; i < nTheta * nPhi; ++i) g.table.values.push_back(std::abs(double(in.finiteFloat())));
            g.table.interpolation = TableInterpolation(in.choice(3));
            return {"goniometric", g, true, {}};
        }
        default: {
            AreaLight a;
            a.center = vec(in);
            a.edgeU = vec(in);
            a.edgeV = vec(in);
            a.radiance = color(in);
            a.samples = 1 + in.choice(16);
            a.twoSided = in.choice(2) == 1;
            return {"area", a, true, {}};
        }
    }
}

template <class Real> void requireUnit(const Vec3T<Real>& v, const char* what) {
    if (!isFinite(v)) fail(std::string(what) + " is not finite");
    if (std::abs(double(glm::length(v)) - 1) > 1e-4) fail(std::string(what) + " is not unit length");
}
void requireIn(double v, double lo, double hi, const char* what) {
    if (!(v >= lo && v <= hi))
        fail(std::string(what) + " = " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
             std::to_string(hi) + "]");
}
template <class Real> void requireFinite(const ColorT<Real>& c, const char* what) {
    if (!isFinite(c)) fail(std::string(what) + " is not finite");
}

template <class Real> void checkResult(const ShadeResultT<Real>& r, bool nonNegativeInputs, const Scene& scene) {
    requireUnit(r.n, "n");
    requireUnit(r.e, "e");
    requireFinite(r.ambient, "ambient");
    requireFinite(r.diffuseSum, "diffuse sum");
    requireFinite(r.specularSum, "specular sum");
    requireFinite(r.total, "total");
    requireFinite(r.displayed, "displayed");
    for (int c = 0; c < 3; ++c) requireIn(r.displayed[c], 0, 1, "displayed channel");
    for (const auto& t : r.lights) {
        requireFinite(t.delivered, "delivered");
        requireFinite(t.diffuse, "diffuse");
        requireFinite(t.specular, "specular");
        if (t.skipped() != SkipReason::LightAtSurfacePoint) {
            requireUnit(t.l, "l");
            requireUnit(t.h, "h");
            if (!isFinite(t.r)) fail("r is not finite");
        }
        if (std::isnan(t.distance) || t.distance < 0) fail("distance is NaN or negative");
        requireIn(t.lambert, 0, 1, "max(0, n·l)");
        requireIn(t.specularBase, 0, 1, "specular base");
        requireIn(t.specularFactor, 0, 1, "specular factor");
        requireIn(t.attenuation, 0, 1e30 * (1 + 1e-6), "attenuation");
        if (std::holds_alternative<SpotLight>(scene.lights[std::size_t(t.lightIndex)].source))
            requireIn(t.spot, 0, 1, "spot factor");
        if (!std::isfinite(t.spot) || !std::isfinite(t.cosAlpha)) fail("spot or cos α not finite");
        if (nonNegativeInputs) {
            for (int c = 0; c < 3; ++c) {
                if (t.diffuse[c] < 0) fail("negative diffuse from non-negative inputs");
                if (t.specular[c] < 0) fail("negative specular from non-negative inputs");
            }
        }
    }
    if (nonNegativeInputs)
        for (int c = 0; c < 3; ++c)
            if (r.total[c] < 0) fail("negative total from non-negative inputs");
}

template <class Real>
void shadeAndCheck(const Scene& scene, const Vec3& x, const Vec3& n, const Vec3& e, const Material& m,
                   bool nonNegative) {
    const Vec3T<Real> xr(x), nr(n), er(e);
    ShadeResultT<Real> r;
    try {
        r = shadeExplainedWithEye(scene, SurfacePointT<Real>{xr, nr, m}, er);
    } catch (const std::invalid_argument&) {
        // Documented (shade_explained.hpp) for a normal without direction, and only for that.
        if (tryNormalize(nr)) fail("std::invalid_argument for a normal that has a direction");
        return;
    }
    if (!tryNormalize(nr)) fail("shaded a normal that has no direction");
    checkResult(r, nonNegative, scene);
}

bool nonNegative(const Color& c) { return c.r >= 0 && c.g >= 0 && c.b >= 0; }

}  // namespace

void checkExplainedShading(const std::uint8_t* data, std::size_t size) {
    ByteReader in(data, size);
    Scene scene;
    scene.model = LightingModel(in.choice(3));
    scene.display = DisplayMode(in.choice(2));
    scene.ambient = color(in);
    const int lights = 1 + in.choice(3);
    for (int j = 0; j < lights; ++j) scene.lights.push_back(readLight(in));
    Material m;
    m.diffuse = color(in);
    m.specular = color(in);
    m.shininess = in.finiteFloat();
    const Vec3 x = vec(in), n = vec(in), e = vec(in);
    bool allNonNegative = nonNegative(scene.ambient) && nonNegative(m.diffuse) && nonNegative(m.specular);
    for (const Light& light : scene.lights) {
        std::visit(
            [&](const auto& l) {
                using L = std::decay_t<decltype(l)>;
                if constexpr (std::is_same_v<L, AreaLight>)
                    allNonNegative = allNonNegative && nonNegative(l.radiance);
                else
                    allNonNegative = allNonNegative && nonNegative(l.intensity);
                if constexpr (std::is_same_v<L, PointLight> || std::is_same_v<L, SpotLight> ||
                              std::is_same_v<L, GoniometricLight>)
                    allNonNegative = allNonNegative && l.attenuation.constant >= 0 && l.attenuation.linear >= 0 &&
                                     l.attenuation.quadratic >= 0;
            },
            light.source);
    }
    auto context = [&](const char* precision) {  // the inputs, for whoever reads the failure
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      " (%s; %s model; x (%g, %g, %g), n (%g, %g, %g), e (%g, %g, %g); r_d (%g, %g, %g), r_s (%g, %g, "
                      "%g), p %g; ambient (%g, %g, %g))",
                      precision, std::string(toString(scene.model)).c_str(), x.x, x.y, x.z, n.x, n.y, n.z, e.x, e.y,
                      e.z, m.diffuse.r, m.diffuse.g, m.diffuse.b, m.specular.r, m.specular.g, m.specular.b, m.shininess,
                      scene.ambient.r, scene.ambient.g, scene.ambient.b);
        std::string text = buf;
        for (const Light& light : scene.lights) text += "; " + describe(light);
        return text;
    };
    try {
        shadeAndCheck<float>(scene, x, n, e, m, allNonNegative);
    } catch (const Violation& v) {
        throw Violation(v.what() + context("float"));
    }
    try {
        shadeAndCheck<double>(scene, x, n, e, m, allNonNegative);
    } catch (const Violation& v) {
        throw Violation(v.what() + context("double"));
    }
}

}  // namespace fuzzcheck
