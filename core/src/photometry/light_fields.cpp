// Scene fields of goniometric and area lights (docs/photometry.md, "Scene fields").
#include "light_fields.hpp"

#include <cmath>
#include <filesystem>

#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"

namespace lightlab::detail {

namespace {

std::optional<TableInterpolation> parseInterpolation(const std::string& s) {
    if (s == "nearest") return TableInterpolation::Nearest;
    if (s == "bilinear") return TableInterpolation::Bilinear;
    if (s == "catmull-rom") return TableInterpolation::CatmullRom;
    return std::nullopt;
}

TableInterpolation readInterpolation(FieldReader& r) {
    const std::string s = r.string("interpolation", "bilinear");
    if (auto i = parseInterpolation(s)) return *i;
    r.fail("interpolation", "\"" + s + "\" is not known, expected \"nearest\", \"bilinear\" or \"catmull-rom\"");
}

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
        r.fail("vertices", describeValue(v) + " is not allowed, expected an array of at least 3 points [[x, y, z], ...]");
    std::vector<Vec3> points;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string key = "vertices[" + std::to_string(i) + "]";
        const Json& p = v[i];
        if (!p.is_array() || p.size() != 3) r.fail(key, describeValue(p) + " is not allowed, expected 3 numbers [x, y, z]");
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
        if (glm::length(a) <= 1e-12 * size) r.fail(key, describeValue(v[i]) + " repeats the next vertex, expected distinct vertices");
        if (glm::dot(glm::cross(a, b), m) < -1e-12 * size * size)
            r.fail("vertices[" + std::to_string((i + 1) % points.size()) + "]",
                   describeValue(v[(i + 1) % points.size()]) + " makes the polygon non-convex, expected a convex polygon "
                   "(vertices in order around it)");
    }
    return points;
}

}  // namespace

GoniometricTable readTable(FieldReader& r) {
    GoniometricTable t;
    const std::string system = r.string("system", "C");
    if (system == "C") t.system = PhotometricSystem::TypeC;
    else if (system == "B") t.system = PhotometricSystem::TypeB;
    else if (system == "A") t.system = PhotometricSystem::TypeA;
    else r.fail("system", "\"" + system + "\" is not a photometric system, expected \"C\", \"B\" or \"A\"");
    const bool typeC = t.system == PhotometricSystem::TypeC;
    auto readAngles = [&](const std::string& key, double lo, double hi, std::vector<double>& out) {
        const Json& v = r.raw(key);
        if (!v.is_array() || v.empty()) r.fail(key, describeValue(v) + " is not allowed, expected a non-empty array of angles in degrees");
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
                r.fail(key + "[" + std::to_string(i) + "]", describeValue(v[i]) + " is not a finite number");
            const double a = v[i].get<double>();
            if (a < lo || a > hi)
                r.fail(key + "[" + std::to_string(i) + "]", describeValue(v[i]) + " is out of range, expected [" +
                                                                describeValue(Json(lo)) + ", " + describeValue(Json(hi)) + "]");
            if (!out.empty() && !(a > out.back()))
                r.fail(key + "[" + std::to_string(i) + "]", describeValue(v[i]) + " does not increase, expected strictly ascending angles");
            out.push_back(a);
        }
    };
    readAngles("theta_deg", typeC ? 0 : -90, typeC ? 180 : 90, t.thetaDeg);
    readAngles("phi_deg", typeC ? 0 : -180, typeC ? 360 : 180, t.phiDeg);
    const Json& rows = r.raw("values");
    if (!rows.is_array() || rows.size() != t.phiDeg.size())
        r.fail("values", "expected one row per phi angle (" + std::to_string(t.phiDeg.size()) + " rows), got " +
                             (rows.is_array() ? std::to_string(rows.size()) + " rows" : "a " + jsonTypeName(rows)));
    for (std::size_t p = 0; p < rows.size(); ++p) {
        const std::string rowPath = "values[" + std::to_string(p) + "]";
        if (!rows[p].is_array() || rows[p].size() != t.thetaDeg.size())
            r.fail(rowPath, "expected " + std::to_string(t.thetaDeg.size()) + " values (one per theta angle), got " +
                                describeValue(rows[p]));
        for (std::size_t i = 0; i < rows[p].size(); ++i) {
            const Json& v = rows[p][i];
            const std::string cell = rowPath + "[" + std::to_string(i) + "]";
            if (!v.is_number() || !std::isfinite(v.get<double>())) r.fail(cell, describeValue(v) + " is not a finite number");
            if (v.get<double>() < 0) r.fail(cell, describeValue(v) + " is negative, expected an intensity >= 0");
            t.values.push_back(v.get<double>());
        }
    }
    t.interpolation = readInterpolation(r);
    r.finish("theta_deg, phi_deg, values, interpolation, system");
    return t;
}

GoniometricLight readGoniometricLight(FieldReader& r, const std::string& sceneFile, std::string& finishFields) {
    GoniometricLight g;
    g.position = r.vec3("position");
    g.axis = r.direction("axis", g.axis);
    Vec3 phiZero = r.direction("phi_zero", anyPerpendicular(g.axis));
    phiZero -= glm::dot(phiZero, g.axis) * g.axis;  // make the frame orthonormal
    auto unit = tryNormalize(phiZero);
    if (!unit || glm::length(phiZero) < 1e-9) r.fail("phi_zero", "is parallel to the axis, expected a vector perpendicular to it");
    g.phiZero = *unit;
    g.intensity = r.color("intensity", g.intensity);
    finishFields = "position, axis, phi_zero, intensity, attenuation, ies, table, interpolation, tilt_deg";

    const bool hasIes = r.has("ies"), hasTable = r.has("table");
    if (hasIes && hasTable) r.fail("table", "is given together with \"ies\", expected one of them");
    if (!hasIes && !hasTable) r.fail("table", "missing, expected \"ies\": \"FILE.ies\" or an inline table {theta_deg, phi_deg, values}");
    if (hasTable) {
        FieldReader t(r.raw("table"), r.file(), r.pathOf("table"));
        const bool tableHasInterpolation = t.has("interpolation");
        g.table = readTable(t);
        if (r.has("interpolation")) {
            if (tableHasInterpolation) r.fail("interpolation", "is given both here and in the table, expected it once");
            g.table.interpolation = readInterpolation(r);
        }
        if (r.has("tilt_deg")) r.fail("tilt_deg", "applies to an IES file's TILT data only, expected it with \"ies\"");
        return g;
    }
    g.iesPath = r.string("ies");
    if (g.iesPath.empty()) r.fail("ies", "\"\" is not a file name, expected the path of an IES LM-63 file");
    std::filesystem::path path(g.iesPath);
    if (path.is_relative()) path = std::filesystem::path(sceneFile).parent_path() / path;
    g.sourceFile = path.lexically_normal().string();
    IesFile ies;
    try {
        ies = loadIes(g.sourceFile);
    } catch (const InputError& e) {
        r.fail("ies", "\"" + g.iesPath + "\" cannot be used: " + e.what());
    }
    const TableInterpolation interpolation = readInterpolation(r);
    g.tiltDeg = r.numberInRange("tilt_deg", 0, -180, 180, false, "[-180, 180] degrees");
    if (r.has("tilt_deg") && ies.tilt.kind == IesTilt::Kind::None)
        r.fail("tilt_deg", "has no effect: \"" + g.iesPath + "\" says TILT=NONE, expected no tilt_deg");
    g.table = goniometricTableFromIes(ies, g.tiltDeg, interpolation);
    return g;
}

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
        if (!(a.radius > 1e-12)) r.fail("radius", describeValue(r.raw("radius")) + " is too small, expected a radius > 1e-12");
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
        r.fail("shape", "\"" + shape + "\" is not an area-light shape, expected \"rectangle\", \"disk\" or \"polygon\"");
    }
    a.radiance = r.color("radiance", a.radiance);
    a.samples = r.integer("samples", a.samples, 1, 65536);
    a.twoSided = r.boolean("two_sided", a.twoSided);
    const std::string estimator = r.string("estimator", std::string(toString(a.diffuseEstimator)));
    if (auto e = parseEstimator(estimator)) a.diffuseEstimator = *e;
    else r.fail("estimator", "\"" + estimator + "\" is not an estimator, expected \"closed-form\", \"stratified\", \"uniform\" or \"solid-angle\"");
    const std::string specular = r.string("specular_estimator", std::string(toString(a.specularEstimator)));
    auto e = parseEstimator(specular);
    if (!e || *e == AreaEstimator::ClosedForm)
        r.fail("specular_estimator", "\"" + specular + "\" is not allowed, expected \"stratified\", \"uniform\" or \"solid-angle\" "
                                     "(the specular term has no closed form)");
    a.specularEstimator = *e;
    return a;
}

}  // namespace lightlab::detail
