// The goniometric light: incidence, scene fields (docs/photometry.md, "Scene fields"), description
// and power.
#include "lightlab/lights/goniometric_light.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "light_type.hpp"
#include "lightlab/photometry/flux.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"

namespace lightlab {

EmissionAngles emissionAngles(const GoniometricLight& light, const Vec3& l) {
    // atan2 of (sine, cosine) instead of acos: accurate near 0° and 180° (docs/numerics.md).
    const Vec3 w = -l;
    const Vec3 phi90 = glm::cross(light.axis, light.phiZero);
    EmissionAngles angles;
    angles.cosTheta = glm::dot(w, light.axis);
    const double u = glm::dot(w, light.phiZero), v = glm::dot(w, phi90);
    angles.thetaDeg = std::atan2(std::hypot(u, v), angles.cosTheta) * 180.0 / std::numbers::pi;
    angles.phiDeg = std::atan2(v, u) * 180.0 / std::numbers::pi;
    if (angles.phiDeg < 0) angles.phiDeg += 360.0;
    return angles;
}

/// What the light delivers at x (E9): its table read at the direction of emission (E8), attenuated (E6).
template <class Real> IncidentT<Real> incidentAt(const GoniometricLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in = incidentTowardPosition(light.position, light.attenuation, x);
    if (in.skipped == SkipReason::LightAtSurfacePoint) return in;

    const EmissionAngles angles = emissionAngles(light, Vec3(in.l));
    const double thetaDeg = angles.thetaDeg, phiDeg = angles.phiDeg;
    in.cosAlpha = Real(angles.cosTheta);
    // Saturated to Real's range: a table value near float's limit, or Catmull-Rom's overshoot above it,
    // would be ∞ as a float (found by fuzz_shading).
    in.emission = Real(std::min(light.table.sample(thetaDeg, phiDeg), double(std::numeric_limits<Real>::max())));
    // Saturated like the point light: the attenuation cap (1e30) × a table value (up to 1e30 in a file)
    // exceeds float's range, and ∞ × a channel of 0 would be NaN. So the scalar factor saturates
    // first, then the colour (docs/numerics.md, "Overflow").
    const Real factor = std::min(in.attenuation * in.emission, std::numeric_limits<Real>::max());
    in.delivered = saturateOverflow(saturatingConvert<Real>(light.intensity) * factor);
    if (!light.table.contains(thetaDeg, phiDeg))
        in.skipped = SkipReason::OutsideGoniometricTable;
    else if (isBlack(in.delivered))
        in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const GoniometricLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const GoniometricLight&, const Vec3T<double>&);

Color emittedFlux(const GoniometricLight& light) {
    // E23: the table's Φ (photometry/flux.hpp) scaled by the light's colour, I(θ, φ) = intensity · table(θ, φ).
    return light.intensity * luminousFlux(light.table);
}

namespace detail {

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

/// An inline table {theta_deg, phi_deg, values, interpolation, system}.
GoniometricTable readTable(FieldReader& r) {
    GoniometricTable t;
    const std::string system = r.string("system", "C");
    if (system == "C")
        t.system = PhotometricSystem::TypeC;
    else if (system == "B")
        t.system = PhotometricSystem::TypeB;
    else if (system == "A")
        t.system = PhotometricSystem::TypeA;
    else
        r.fail("system", "\"" + system + "\" is not a photometric system, expected \"C\", \"B\" or \"A\"");
    const bool typeC = t.system == PhotometricSystem::TypeC;
    auto readAngles = [&](const std::string& key, double lo, double hi, std::vector<double>& out) {
        const Json& v = r.raw(key);
        if (!v.is_array() || v.empty())
            r.fail(key, describeValue(v) + " is not allowed, expected a non-empty array of angles in degrees");
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
                r.fail(key + "[" + std::to_string(i) + "]", describeValue(v[i]) + " is not a finite number");
            const double a = v[i].get<double>();
            if (a < lo || a > hi)
                r.fail(key + "[" + std::to_string(i) + "]", describeValue(v[i]) + " is out of range, expected [" +
                                                                describeValue(Json(lo)) + ", " +
                                                                describeValue(Json(hi)) + "]");
            if (!out.empty() && !(a > out.back()))
                r.fail(key + "[" + std::to_string(i) + "]",
                       describeValue(v[i]) + " does not increase, expected strictly ascending angles");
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
            if (!v.is_number() || !std::isfinite(v.get<double>()))
                r.fail(cell, describeValue(v) + " is not a finite number");
            if (v.get<double>() < 0) r.fail(cell, describeValue(v) + " is negative, expected an intensity >= 0");
            t.values.push_back(v.get<double>());
        }
    }
    t.interpolation = readInterpolation(r);
    r.finish("theta_deg, phi_deg, values, interpolation, system");
    return t;
}

/// The fields before the attenuation: position, axis, phi_zero, intensity, then ies | table,
/// interpolation, tilt_deg.
GoniometricLight readFieldsBeforeAttenuation(FieldReader& r, const std::string& sceneFile, std::string& finishFields) {
    GoniometricLight g;
    g.position = r.vec3("position");
    g.axis = r.direction("axis", g.axis);
    Vec3 phiZero = r.direction("phi_zero", anyPerpendicular(g.axis));
    phiZero -= glm::dot(phiZero, g.axis) * g.axis;  // make the frame orthonormal
    auto unit = tryNormalize(phiZero);
    if (!unit || glm::length(phiZero) < 1e-9)
        r.fail("phi_zero", "is parallel to the axis, expected a vector perpendicular to it");
    g.phiZero = *unit;
    g.intensity = r.color("intensity", g.intensity);
    finishFields = "position, axis, phi_zero, intensity, attenuation, ies, table, interpolation, tilt_deg";

    const bool hasIes = r.has("ies"), hasTable = r.has("table");
    if (hasIes && hasTable) r.fail("table", "is given together with \"ies\", expected one of them");
    if (!hasIes && !hasTable)
        r.fail("table", "missing, expected \"ies\": \"FILE.ies\" or an inline table {theta_deg, phi_deg, values}");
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

}  // namespace

const LightType kGoniometricLightType = {
    "goniometric",
    [](FieldReader& r, const std::string& sceneFile, std::string& fields) -> LightSource {
        GoniometricLight g = readFieldsBeforeAttenuation(r, sceneFile, fields);
        g.attenuation = readAttenuation(r);
        return g;
    },
    [](const LightSource& s, OrderedJson& j) {
        const auto& g = std::get<GoniometricLight>(s);
        j["position"] = vecJson(g.position);
        j["axis"] = vecJson(g.axis);
        j["phi_zero"] = vecJson(g.phiZero);
        j["intensity"] = rgbJson(g.intensity);
        j["attenuation"] = attenuationJson(g.attenuation);
        if (!g.iesPath.empty()) {  // read back from the file, as the scene named it
            j["ies"] = g.iesPath;
            j["interpolation"] = std::string(toString(g.table.interpolation));
            if (g.tiltDeg != 0) j["tilt_deg"] = g.tiltDeg;
            return;
        }
        OrderedJson rows = OrderedJson::array();
        for (std::size_t p = 0; p < g.table.phiDeg.size(); ++p) {
            OrderedJson row = OrderedJson::array();
            for (std::size_t t = 0; t < g.table.thetaDeg.size(); ++t) row.push_back(g.table.at(p, t));
            rows.push_back(row);
        }
        j["table"] = OrderedJson{{"theta_deg", g.table.thetaDeg},
                                 {"phi_deg", g.table.phiDeg},
                                 {"values", rows},
                                 {"interpolation", std::string(toString(g.table.interpolation))}};
        if (g.table.system != PhotometricSystem::TypeC) j["table"]["system"] = std::string(toString(g.table.system));
    },
    [](const LightSource& s) {
        const auto& g = std::get<GoniometricLight>(s);
        std::ostringstream out;
        out << "at " << vecText(g.position) << ", axis " << vecText(g.axis) << ", table " << g.table.thetaDeg.size()
            << " x " << g.table.phiDeg.size() << " (" << toString(g.table.interpolation) << ")";
        if (!g.sourceFile.empty()) out << " from " << g.sourceFile;
        return out.str();
    },
    [](const LightSource& s) -> std::optional<Color> { return emittedFlux(std::get<GoniometricLight>(s)); },
    [](const LightSource& s) { return std::get<GoniometricLight>(s).position; },
    [](LightSource& s, const Vec3& v) { std::get<GoniometricLight>(s).position = v; },
    [](const LightSource& s) -> const Attenuation* { return &std::get<GoniometricLight>(s).attenuation; },
};

}  // namespace detail

}  // namespace lightlab
