#include "app/views/cross_section.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/views/inspection.hpp"

namespace lightlab::lab {

PlaneFrame makePlaneFrame(const Point3& x, const Vec3& n, const Vec3& along) {
    PlaneFrame f;
    f.origin = x;
    f.n = normalizeOr(n, Vec3(0, 0, 1));
    f.u = normalizeOr(along - glm::dot(along, f.n) * f.n, anyPerpendicular(f.n));
    f.b = glm::cross(f.u, f.n);
    return f;
}

glm::dvec2 toPlane(const PlaneFrame& f, const Vec3& d) { return {glm::dot(d, f.u), glm::dot(d, f.n)}; }

double outOfPlane(const PlaneFrame& f, const Vec3& d) { return glm::dot(d, f.b); }

Vec3 fromPlane(const PlaneFrame& f, const glm::dvec2& inPlane, double out) {
    const double w = std::clamp(out, -0.995, 0.995);
    const double len = std::hypot(inPlane.x, inPlane.y);
    const glm::dvec2 d = len > 0 ? inPlane / len : glm::dvec2(0, 1);
    const double s = std::sqrt(1 - w * w);
    return normalizeOr(f.u * (d.x * s) + f.n * (d.y * s) + f.b * w, f.n);
}

namespace {
glm::dvec2 pointToPlane(const PlaneFrame& f, const Point3& p) { return toPlane(f, p - f.origin); }

std::vector<std::vector<glm::dvec2>> clipToDisc(const std::vector<glm::dvec2>& points, double extent) {
    std::vector<std::vector<glm::dvec2>> runs(1);
    for (const auto& p : points) {
        if (glm::dot(p, p) <= extent * extent)
            runs.back().push_back(p);
        else if (!runs.back().empty())
            runs.emplace_back();
    }
    runs.erase(std::remove_if(runs.begin(), runs.end(), [](const auto& r) { return r.size() < 2; }), runs.end());
    return runs;
}

std::vector<glm::dvec2> sphereCut(const Sphere& s, const PlaneFrame& f) {
    // The plane (through x, normal b) cuts the sphere in a circle around the centre's projection.
    const double dc = glm::dot(s.center - f.origin, f.b);
    const double r2 = s.radius * s.radius - dc * dc;
    std::vector<glm::dvec2> pts;
    if (r2 <= 0) return pts;
    const double r = std::sqrt(r2);
    const glm::dvec2 c = pointToPlane(f, s.center - dc * f.b);
    for (int i = 0; i <= 96; ++i) {
        const double a = 2 * std::numbers::pi * i / 96.0;
        pts.push_back(c + r * glm::dvec2(std::cos(a), std::sin(a)));
    }
    return pts;
}

std::vector<glm::dvec2> planeCut(const Plane& p, const PlaneFrame& f, double extent) {
    const Vec3 dir = normalizeOr(glm::cross(p.normal, f.b), f.u);
    const Vec3 pn = normalizeOr(p.normal, Vec3(0, 1, 0));
    // The line of the cut passes through the point of the plane closest to x.
    const Point3 onPlane = f.origin - glm::dot(f.origin - p.point, pn) * pn;
    const Vec3 a = anyPerpendicular(p.normal), bb = glm::cross(p.normal, a);
    std::vector<glm::dvec2> pts;
    for (int i = -64; i <= 64; ++i) {
        const Point3 q = onPlane + dir * (extent * i / 64.0);
        const Vec3 local = q - p.point;
        // The square's axes as core's intersection uses them (geometry.cpp).
        if (p.halfSize > 0 && (std::abs(glm::dot(local, a)) > p.halfSize || std::abs(glm::dot(local, bb)) > p.halfSize))
            continue;
        pts.push_back(pointToPlane(f, q));
    }
    return pts;
}

std::vector<glm::dvec2> boxCut(const Box& box, const PlaneFrame& f) {
    // Where the plane crosses the box's 12 edges, sorted by angle around their centroid.
    const Vec3 h = box.size * 0.5;
    std::vector<glm::dvec2> pts;
    auto corner = [&](int i) {
        return box.center + Vec3((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
    };
    for (int i = 0; i < 8; ++i)
        for (int bit : {1, 2, 4}) {
            if (i & bit) continue;
            const Point3 a = corner(i), c = corner(i | bit);
            const double da = glm::dot(a - f.origin, f.b), dcv = glm::dot(c - f.origin, f.b);
            if ((da < 0) == (dcv < 0) || da == dcv) continue;
            const double t = da / (da - dcv);
            pts.push_back(pointToPlane(f, a + (c - a) * t));
        }
    if (pts.size() < 3) return {};
    glm::dvec2 centroid(0);
    for (const auto& p : pts) centroid += p;
    centroid /= double(pts.size());
    std::sort(pts.begin(), pts.end(), [&](const glm::dvec2& p, const glm::dvec2& q) {
        return std::atan2(p.y - centroid.y, p.x - centroid.x) < std::atan2(q.y - centroid.y, q.x - centroid.x);
    });
    // Densify the edges so that clipping to the disc keeps the part near x.
    std::vector<glm::dvec2> dense;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const glm::dvec2 a = pts[i], c = pts[(i + 1) % pts.size()];
        for (int k = 0; k < 32; ++k) dense.push_back(a + (c - a) * (k / 32.0));
    }
    dense.push_back(dense.front());
    return dense;
}
}  // namespace

std::vector<std::vector<glm::dvec2>> surfaceCurve(const Shape& shape, const PlaneFrame& f, double extent) {
    std::vector<glm::dvec2> pts;
    if (auto* s = std::get_if<Sphere>(&shape))
        pts = sphereCut(*s, f);
    else if (auto* p = std::get_if<Plane>(&shape))
        pts = planeCut(*p, f, extent);
    else if (auto* b = std::get_if<Box>(&shape))
        pts = boxCut(*b, f);
    return clipToDisc(pts, extent);
}

std::vector<LobeSample> sampleLobe(const Scene& scene, const SurfacePointT<double>& point, const PlaneFrame& f,
                                   int light, int count) {
    std::vector<LobeSample> lobe;
    if (count < 2) return lobe;
    lobe.reserve(std::size_t(count));
    const Vec3 n = normalizeOr(point.n, f.n);
    for (int i = 0; i < count; ++i) {
        LobeSample s;
        s.angleDeg = -90.0 + 180.0 * i / (count - 1);
        const double a = s.angleDeg * std::numbers::pi / 180.0;
        s.direction = normalizeOr(f.n * std::cos(a) + f.u * std::sin(a), f.n);
        if (light >= 0 && light < int(scene.lights.size())) {
            const LightTermsT<double> t = shadeOneLight(scene, light, point.x, n, s.direction, point.material);
            s.diffuse = luminance(t.diffuse);
            s.specular = luminance(t.specular);
        } else {
            const ShadeResult r = shadeExplainedWithEye(scene, point, s.direction);
            s.diffuse = luminance(r.diffuseSum);
            s.specular = luminance(r.specularSum);
        }
        lobe.push_back(s);
    }
    return lobe;
}

LobeComparison compareLobes(const Scene& scene, const SurfacePointT<double>& point, const PlaneFrame& f, int light,
                            int count) {
    LobeComparison c;
    if (scene.model == LightingModel::Lambert) return c;
    const double shininess = point.material.shininess;
    c.p = scene.model == LightingModel::BlinnPhong ? shininess / 4 : shininess;
    c.q = 4 * c.p;
    Scene as = scene;
    SurfacePointT<double> at = point;
    as.model = LightingModel::Phong;
    at.material.shininess = c.p;
    c.phong = sampleLobe(as, at, f, light, count);
    as.model = LightingModel::BlinnPhong;
    at.material.shininess = c.q;
    c.blinnPhong = sampleLobe(as, at, f, light, count);
    return c;
}

}  // namespace lightlab::lab
