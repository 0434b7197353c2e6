#include "lightlab/lights/light.hpp"

#include <cstdio>
#include <sstream>

namespace lightlab {

namespace {
template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

std::string vec(const Vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
    return buf;
}
std::string rgb(const Color& c) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "I = (%g, %g, %g)", c.r, c.g, c.b);
    return buf;
}
}  // namespace

std::string_view lightTypeName(const Light& light) {
    return std::visit(Overloaded{
                          [](const PointLight&) { return std::string_view("point"); },
                          [](const DirectionalLight&) { return std::string_view("directional"); },
                          [](const SpotLight&) { return std::string_view("spot"); },
                          [](const GoniometricLight&) { return std::string_view("goniometric"); },
                          [](const AreaLight&) { return std::string_view("area"); },
                      },
                      light.kind);
}

std::string describe(const Light& light) {
    std::ostringstream out;
    out << lightTypeName(light) << " '" << light.name << "' ";
    std::visit(Overloaded{
                   [&](const PointLight& p) { out << "at " << vec(p.position) << ", " << rgb(p.intensity); },
                   [&](const DirectionalLight& d) { out << "toward " << vec(d.direction) << ", " << rgb(d.intensity); },
                   [&](const SpotLight& s) {
                       out << "at " << vec(s.position) << ", axis " << vec(s.axis) << ", cutoff " << s.cutoffDeg
                           << " deg, exponent " << s.exponent << ", " << rgb(s.intensity);
                   },
                   [&](const GoniometricLight& g) {
                       out << "at " << vec(g.position) << ", axis " << vec(g.axis) << ", table "
                           << g.table.thetaDeg.size() << " x " << g.table.phiDeg.size() << " ("
                           << toString(g.table.interpolation) << ")";
                       if (!g.sourceFile.empty()) out << " from " << g.sourceFile;
                   },
                   [&](const AreaLight& a) {
                       out << toString(a.shape) << " at " << vec(a.center) << ", area " << a.area() << ", diffuse "
                           << toString(a.diffuseEstimator) << ", specular " << toString(a.specularEstimator) << " ("
                           << a.samples << " samples), L = (" << a.radiance.r << ", " << a.radiance.g << ", "
                           << a.radiance.b << ")" << (a.twoSided ? ", two-sided" : "");
                   },
               },
               light.kind);
    if (!light.enabled) out << " [off]";
    return out.str();
}

bool isAtInfinity(const Light& light) { return std::holds_alternative<DirectionalLight>(light.kind); }

Vec3 lightPositionOrDirection(const Light& light) {
    return std::visit(Overloaded{
                          [](const PointLight& p) { return p.position; },
                          [](const DirectionalLight& d) { return d.direction; },
                          [](const SpotLight& s) { return s.position; },
                          [](const GoniometricLight& g) { return g.position; },
                          [](const AreaLight& a) { return a.center; },
                      },
                      light.kind);
}

void setLightPositionOrDirection(Light& light, const Vec3& v) {
    std::visit(Overloaded{
                   [&](PointLight& p) { p.position = v; },
                   [&](DirectionalLight& d) { d.direction = normalizeOr(v, d.direction); },
                   [&](SpotLight& s) { s.position = v; },
                   [&](GoniometricLight& g) { g.position = v; },
                   [&](AreaLight& a) { a.center = v; },
               },
               light.kind);
}

}  // namespace lightlab
