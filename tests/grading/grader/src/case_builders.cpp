#include "lightlab_grading/case_builders.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab::grading::cases {

namespace {
Case start(std::string name, std::string hint) {
    Case c;
    c.name = std::move(name);
    c.hint = std::move(hint);
    return c;
}
}  // namespace

Case lambert(std::string name, dvec3 n, dvec3 l, dvec3 rd, dvec3 I, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, unitF32(n));
    push(c.in, unitF32(l));
    push(c.in, f32(rd));
    push(c.in, f32(I));
    return c;
}

Case ambientDiffuse(std::string name, dvec3 n, dvec3 l, dvec3 rd, dvec3 Ia, dvec3 I, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, unitF32(n));
    push(c.in, unitF32(l));
    push(c.in, f32(rd));
    push(c.in, f32(Ia));
    push(c.in, f32(I));
    return c;
}

Case reflection(std::string name, dvec3 n, dvec3 l, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, unitF32(n));
    push(c.in, unitF32(l));
    return c;
}

Case phong(std::string name, dvec3 n, dvec3 l, dvec3 e, dvec3 rs, dvec3 I, double p, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, unitF32(n));
    push(c.in, unitF32(l));
    push(c.in, unitF32(e));
    push(c.in, f32(rs));
    push(c.in, f32(I));
    push(c.in, f32(p));
    return c;
}

Case halfVector(std::string name, dvec3 l, dvec3 e, dvec3 n, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, unitF32(l));
    push(c.in, unitF32(e));
    push(c.in, unitF32(n));
    return c;
}

Case halfVectorOpposite(std::string name, dvec3 l, dvec3 n, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    const dvec3 lf = unitF32(l);
    push(c.in, lf);
    push(c.in, -lf);
    push(c.in, unitF32(n));
    return c;
}

Case blinnPhong(std::string name, dvec3 n, dvec3 l, dvec3 e, dvec3 rs, dvec3 I, double q, std::string hint) {
    Case c = phong(std::move(name), n, l, e, rs, I, q, std::move(hint));
    return c;
}

Case pointLight(std::string name, dvec3 position, dvec3 I, dvec3 attenuation, dvec3 x, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, f32(position));
    push(c.in, f32(I));
    push(c.in, f32(attenuation));
    push(c.in, f32(x));
    return c;
}

Case spot(std::string name, dvec3 axis, dvec3 l, double cutoffDeg, double exponent, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, unitF32(axis));
    push(c.in, unitF32(l));
    push(c.in, f32(cutoffDeg));
    push(c.in, f32(exponent));
    return c;
}

Case table(std::string name, std::vector<double> thetas, std::vector<double> phis, std::vector<double> values,
           double theta, double phi, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, double(thetas.size()));
    push(c.in, double(phis.size()));
    for (double t : thetas) push(c.in, f32(t));
    for (double p : phis) push(c.in, f32(p));
    for (double v : values) push(c.in, f32(v));
    push(c.in, f32(theta));
    push(c.in, f32(phi));
    return c;
}

Case fullModel(std::string name, dvec3 n, dvec3 e, dvec3 rd, dvec3 rs, double shininess, int model, dvec3 Ia,
               std::vector<std::pair<dvec3, dvec3>> lights, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, unitF32(n));
    push(c.in, unitF32(e));
    push(c.in, f32(rd));
    push(c.in, f32(rs));
    push(c.in, f32(shininess));
    push(c.in, double(model));
    push(c.in, f32(Ia));
    push(c.in, double(lights.size()));
    for (const auto& [l, f] : lights) {
        push(c.in, unitF32(l));
        push(c.in, f32(f));
    }
    return c;
}

Case display(std::string name, dvec3 color, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, f32(color));
    return c;
}

Case matchExponent(std::string name, double p, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, f32(p));
    return c;
}

Case areaLight(std::string name, dvec3 center, dvec3 edgeU, dvec3 edgeV, dvec3 radiance, bool twoSided, int k,
               std::vector<double> jitter, dvec3 x, dvec3 n, dvec3 rd, std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, f32(center));
    push(c.in, f32(edgeU));
    push(c.in, f32(edgeV));
    push(c.in, f32(radiance));
    push(c.in, twoSided ? 1.0 : 0.0);
    push(c.in, double(k));
    jitter.resize(2 * std::size_t(k) * std::size_t(k), 0.5);
    for (double j : jitter) push(c.in, f32(j));
    push(c.in, f32(x));
    push(c.in, unitF32(n));
    push(c.in, f32(rd));
    return c;
}

dvec3 cieLikeCmf(double nm) {
    // g(λ; μ, σ1, σ2) = exp(−(λ − μ)² / (2σ²)), σ = σ1 below μ and σ2 above.
    auto g = [nm](double mu, double below, double above) {
        const double t = (nm - mu) / (nm < mu ? below : above);
        return std::exp(-0.5 * t * t);
    };
    const double x = 1.056 * g(599.8, 37.9, 31.0) + 0.362 * g(442.0, 16.0, 26.7) - 0.065 * g(501.1, 20.4, 26.2);
    const double y = 0.821 * g(568.8, 46.9, 40.5) + 0.286 * g(530.9, 16.3, 31.1);
    const double z = 1.217 * g(437.0, 11.8, 36.0) + 0.681 * g(459.0, 26.0, 13.8);
    return {std::max(0.0, x), y, z};
}

Case spectralColour(std::string name, double bandNm, const std::function<double(double)>& light,
                    const std::function<double(double)>& reflectance, dvec3 xyzIn, std::string hint) {
    std::vector<double> s, r;
    std::vector<dvec3> cmf;
    const int n = int(std::lround(400.0 / bandNm)) + 1;
    for (int i = 0; i < n; ++i) {
        const double nm = 380.0 + i * bandNm;
        s.push_back(light(nm));
        r.push_back(reflectance(nm));
        cmf.push_back(cieLikeCmf(nm));
    }
    return spectralColourSamples(std::move(name), bandNm, s, r, cmf, xyzIn, std::move(hint));
}

Case spectralColourSamples(std::string name, double bandNm, const std::vector<double>& light,
                           const std::vector<double>& reflectance, const std::vector<dvec3>& cmf, dvec3 xyzIn,
                           std::string hint) {
    Case c = start(std::move(name), std::move(hint));
    push(c.in, double(light.size()));
    push(c.in, f32(bandNm));
    for (double v : light) push(c.in, f32(v));
    for (double v : reflectance) push(c.in, f32(v));
    for (const dvec3& v : cmf) push(c.in, f32(v.x));
    for (const dvec3& v : cmf) push(c.in, f32(v.y));
    for (const dvec3& v : cmf) push(c.in, f32(v.z));
    push(c.in, f32(xyzIn));
    return c;
}

}  // namespace lightlab::grading::cases
