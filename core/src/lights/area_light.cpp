// The area light: shape, samples, scene fields (docs/photometry.md, "Scene fields"), description and
// power.
#include "lightlab/lights/area_light.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "light_type.hpp"
#include "lightlab/photometry/area_sampling.hpp"

namespace lightlab {

std::string_view toString(AreaShape s) {
    switch (s) {
        case AreaShape::Rectangle: return "rectangle";
        case AreaShape::Disk: return "disk";
        case AreaShape::Polygon: return "polygon";
    }
    return "rectangle";
}

std::string_view toString(AreaEstimator e) {
    switch (e) {
        case AreaEstimator::ClosedForm: return "closed-form";
        case AreaEstimator::Stratified: return "stratified";
        case AreaEstimator::UniformArea: return "uniform";
        case AreaEstimator::SolidAngle: return "solid-angle";
    }
    return "stratified";
}

Vec3 AreaLight::normal() const {
    switch (shape) {
        case AreaShape::Rectangle: return normalizeOr(glm::cross(edgeU, edgeV), Vec3(0, 0, 1));
        case AreaShape::Disk: return normalizeOr(diskNormal, Vec3(0, 0, 1));
        case AreaShape::Polygon: {  // Newell's normal: robust for any planar polygon, front by the winding
            Vec3 sum(0);
            for (std::size_t i = 0; i < polygonOffsets.size(); ++i)
                sum += glm::cross(polygonOffsets[i], polygonOffsets[(i + 1) % polygonOffsets.size()]);
            return normalizeOr(sum, Vec3(0, 0, 1));
        }
    }
    return Vec3(0, 0, 1);
}

double AreaLight::area() const {
    switch (shape) {
        case AreaShape::Rectangle: return glm::length(glm::cross(edgeU, edgeV));
        case AreaShape::Disk: return std::numbers::pi * radius * radius;
        case AreaShape::Polygon: {
            Vec3 sum(0);
            for (std::size_t i = 0; i < polygonOffsets.size(); ++i)
                sum += glm::cross(polygonOffsets[i], polygonOffsets[(i + 1) % polygonOffsets.size()]);
            return 0.5 * glm::length(sum);
        }
    }
    return 0;
}

std::vector<Point3> AreaLight::corners() const {
    std::vector<Point3> c;
    if (shape == AreaShape::Rectangle) {
        const Vec3 hu = 0.5 * edgeU, hv = 0.5 * edgeV;
        c = {center - hu - hv, center + hu - hv, center + hu + hv, center - hu + hv};
    } else if (shape == AreaShape::Polygon) {
        for (const Vec3& o : polygonOffsets) c.push_back(center + o);
    }
    return c;
}

void AreaLight::tangents(Vec3& first, Vec3& second) const {
    const Vec3 m = normal();
    first = shape == AreaShape::Rectangle ? normalizeOr(edgeU, anyPerpendicular(m))
            : shape == AreaShape::Polygon && !polygonOffsets.empty()
                ? normalizeOr(polygonOffsets[0], anyPerpendicular(m))
                : anyPerpendicular(m);
    first = normalizeOr(first - glm::dot(first, m) * m, anyPerpendicular(m));
    second = glm::cross(m, first);
}

template <class Real>
std::vector<IncidentT<Real>> sampleIncidents(const AreaLight& light, const Vec3T<Real>& x, AreaEstimator estimator) {
    const std::vector<AreaSample> samples = sampleAreaLight(light, Vec3(x), estimator, light.samples, 0);
    std::vector<IncidentT<Real>> incidents;
    incidents.reserve(samples.size());
    for (const AreaSample& s : samples) {
        IncidentT<Real> in;
        in.l = Vec3T<Real>(s.l);
        in.distance = Real(s.distance);
        if (s.status != AreaSampleStatus::Emits) {
            in.skipped = s.distance > 0 ? SkipReason::AreaLightFacingAway : SkipReason::LightAtSurfacePoint;
            incidents.push_back(in);
            continue;
        }
        // A small emitter of weight w toward x delivers L · w. Shown as the inverse-square law times an
        // "emission" w d² (= cos θ' · A/N for the area estimators: the patch's intensity L cos θ' dA / L).
        // Saturated (docs/numerics.md, "Overflow"): a point within ~1e-19 of a sample has a weight beyond
        // float's range, and ∞ × a radiance channel of 0 would be NaN. The inverse square is capped
        // at 1e30 like a point light's attenuation.
        constexpr Real top = std::numeric_limits<Real>::max();
        in.attenuation = Real(std::min(1.0 / (s.distance * s.distance), 1e30));
        in.emission = Real(std::min(s.weight * s.distance * s.distance, double(top)));
        const double cosEmitter = glm::dot(light.normal(), -s.l);
        in.cosAlpha = Real(light.twoSided ? std::abs(cosEmitter) : cosEmitter);
        in.delivered =
            saturateOverflow(saturatingConvert<Real>(light.radiance) * Real(std::min(s.weight, double(top))));
        incidents.push_back(in);
    }
    return incidents;
}

template <class Real> std::vector<IncidentT<Real>> sampleIncidents(const AreaLight& light, const Vec3T<Real>& x) {
    return sampleIncidents(light, x, samplingEstimatorOf(light));
}

template std::vector<IncidentT<float>> sampleIncidents(const AreaLight&, const Vec3T<float>&);
template std::vector<IncidentT<double>> sampleIncidents(const AreaLight&, const Vec3T<double>&);
template std::vector<IncidentT<float>> sampleIncidents(const AreaLight&, const Vec3T<float>&, AreaEstimator);
template std::vector<IncidentT<double>> sampleIncidents(const AreaLight&, const Vec3T<double>&, AreaEstimator);

Color emittedFlux(const AreaLight& light) {
    // E23 for a uniform emitter: each patch dA radiates L cos θ' dA, and ∫ cos θ' dω over its front
    // hemisphere is π, so Φ = π L A; a two-sided light radiates from both sides, Φ = 2π L A.
    return light.radiance * ((light.twoSided ? 2 : 1) * std::numbers::pi * light.area());
}

namespace detail {

namespace {

std::optional<AreaEstimator> parseEstimator(const std::string& s) {
    if (s == "closed-form") return AreaEstimator::ClosedForm;
    if (s == "stratified") return AreaEstimator::Stratified;
    if (s == "uniform") return AreaEstimator::UniformArea;
    if (s == "solid-angle") return AreaEstimator::SolidAngle;
    return std::nullopt;
}

/// Vertices of a polygon light: at least 3, planar, convex, no two alike; returned as given.
std::vector<Vec3> readVertices(FieldReader& r) {
    const Json& v = r.raw("vertices");
    if (!v.is_array() || v.size() < 3)
        r.fail("vertices",
               describeValue(v) + " is not allowed, expected an array of at least 3 points [[x, y, z], ...]");
    std::vector<Vec3> points;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string key = "vertices[" + std::to_string(i) + "]";
        const Json& p = v[i];
        if (!p.is_array() || p.size() != 3)
            r.fail(key, describeValue(p) + " is not allowed, expected 3 numbers [x, y, z]");
        Vec3 q;
        for (int k = 0; k < 3; ++k) {
            const Json& c = p[std::size_t(k)];
            if (!c.is_number() || !std::isfinite(c.get<double>()) || std::abs(c.get<double>()) > kMaxCoordinate)
                r.fail(key, describeValue(p) + " is not allowed, expected 3 finite numbers within [-1e15, 1e15]");
            q[k] = c.get<double>();
        }
        points.push_back(q);
    }
    // Newell's normal gives the plane and, by its sign, the front (counter-clockwise seen from it).
    Vec3 newell(0);
    double size = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        newell += glm::cross(points[i], points[(i + 1) % points.size()]);
        size = std::max(size, glm::length(points[i] - points[0]));
    }
    const double area2 = glm::length(newell);
    if (!(area2 > 1e-12 * size * size) || !(size > 0))
        r.fail("vertices", "span no area (all on one line or one point), expected a convex polygon");
    const Vec3 m = newell / area2;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string key = "vertices[" + std::to_string(i) + "]";
        if (std::abs(glm::dot(points[i] - points[0], m)) > 1e-6 * size)
            r.fail(key, describeValue(v[i]) + " is off the plane of the others, expected a planar polygon");
        const Vec3 a = points[(i + 1) % points.size()] - points[i];
        const Vec3 b = points[(i + 2) % points.size()] - points[(i + 1) % points.size()];
        if (glm::length(a) <= 1e-12 * size)
            r.fail(key, describeValue(v[i]) + " repeats the next vertex, expected distinct vertices");
        if (glm::dot(glm::cross(a, b), m) < -1e-12 * size * size)
            r.fail("vertices[" + std::to_string((i + 1) % points.size()) + "]",
                   describeValue(v[(i + 1) % points.size()]) +
                       " makes the polygon non-convex, expected a convex polygon "
                       "(vertices in order around it)");
    }
    return points;
}

/// The fields of an "area" light after type, name and enabled.
AreaLight readAreaLight(FieldReader& r, std::string& finishFields) {
    AreaLight a;
    const std::string shape = r.string("shape", "rectangle");
    const std::string common = "shape, radiance, samples, two_sided, estimator, specular_estimator, ";
    if (shape == "rectangle") {
        a.shape = AreaShape::Rectangle;
        a.center = r.vec3("center");
        a.edgeU = r.vec3("u", a.edgeU);
        a.edgeV = r.vec3("v", a.edgeV);
        if (!(glm::length(glm::cross(a.edgeU, a.edgeV)) > 1e-12))
            r.fail("v", "spans no area with u (zero or parallel edges), expected two non-parallel edge vectors");
        finishFields = common + "center, u, v";
    } else if (shape == "disk") {
        a.shape = AreaShape::Disk;
        a.center = r.vec3("center");
        a.diskNormal = r.direction("normal");
        a.radius = r.numberInRange("radius", a.radius, 0, 1e15, true, "(0, 1e15]");
        if (!(a.radius > 1e-12))
            r.fail("radius", describeValue(r.raw("radius")) + " is too small, expected a radius > 1e-12");
        finishFields = common + "center, normal, radius";
    } else if (shape == "polygon") {
        a.shape = AreaShape::Polygon;
        const std::vector<Vec3> vertices = readVertices(r);
        Vec3 mean(0);
        for (const Vec3& v : vertices) mean += v;
        a.center = mean / double(vertices.size());
        for (const Vec3& v : vertices) a.polygonOffsets.push_back(v - a.center);
        finishFields = common + "vertices";
    } else {
        r.fail("shape",
               "\"" + shape + "\" is not an area-light shape, expected \"rectangle\", \"disk\" or \"polygon\"");
    }
    a.radiance = r.color("radiance", a.radiance);
    a.samples = r.integer("samples", a.samples, 1, 65536);
    a.twoSided = r.boolean("two_sided", a.twoSided);
    const std::string estimator = r.string("estimator", std::string(toString(a.diffuseEstimator)));
    if (auto e = parseEstimator(estimator))
        a.diffuseEstimator = *e;
    else
        r.fail("estimator",
               "\"" + estimator +
                   "\" is not an estimator, expected \"closed-form\", \"stratified\", \"uniform\" or \"solid-angle\"");
    const std::string specular = r.string("specular_estimator", std::string(toString(a.specularEstimator)));
    auto e = parseEstimator(specular);
    if (!e || *e == AreaEstimator::ClosedForm)
        r.fail("specular_estimator", "\"" + specular +
                                         "\" is not allowed, expected \"stratified\", \"uniform\" or \"solid-angle\" "
                                         "(the specular term has no closed form)");
    a.specularEstimator = *e;
    return a;
}

}  // namespace

const LightType kAreaLightType = {
    "area",
    [](FieldReader& r, const std::string&, std::string& fields) -> LightSource { return readAreaLight(r, fields); },
    [](const LightSource& s, OrderedJson& j) {
        const auto& a = std::get<AreaLight>(s);
        j["shape"] = std::string(toString(a.shape));
        switch (a.shape) {
            case AreaShape::Rectangle:
                j["center"] = vecJson(a.center);
                j["u"] = vecJson(a.edgeU);
                j["v"] = vecJson(a.edgeV);
                break;
            case AreaShape::Disk:
                j["center"] = vecJson(a.center);
                j["normal"] = vecJson(a.diskNormal);
                j["radius"] = a.radius;
                break;
            case AreaShape::Polygon: {
                OrderedJson vertices = OrderedJson::array();
                for (const Point3& p : a.corners()) vertices.push_back(vecJson(p));
                j["vertices"] = vertices;
                break;
            }
        }
        j["radiance"] = rgbJson(a.radiance);
        j["samples"] = a.samples;
        j["two_sided"] = a.twoSided;
        j["estimator"] = std::string(toString(a.diffuseEstimator));
        j["specular_estimator"] = std::string(toString(a.specularEstimator));
    },
    [](const LightSource& s) {
        const auto& a = std::get<AreaLight>(s);
        std::ostringstream out;
        out << toString(a.shape) << " at " << vecText(a.center) << ", area " << a.area() << ", diffuse "
            << toString(a.diffuseEstimator) << ", specular " << toString(a.specularEstimator) << " (" << a.samples
            << " samples), L = (" << a.radiance.r << ", " << a.radiance.g << ", " << a.radiance.b << ")"
            << (a.twoSided ? ", two-sided" : "");
        return out.str();
    },
    [](const LightSource& s) -> std::optional<Color> { return emittedFlux(std::get<AreaLight>(s)); },
    [](const LightSource& s) { return std::get<AreaLight>(s).center; },
    [](LightSource& s, const Vec3& v) { std::get<AreaLight>(s).center = v; },
    [](const LightSource&) -> const Attenuation* { return nullptr; },
};

}  // namespace detail

}  // namespace lightlab
