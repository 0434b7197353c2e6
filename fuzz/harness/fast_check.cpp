// fuzz_fast's property: the fast path on arbitrary inputs within what a scene file and the geometry can
// produce (fuzz_checks.hpp): coordinates within ±1e15, colours in [0, 1e30], exponents in [0, 1e9],
// cutoffs in (0°, 180°], attenuation ≥ 0 and not all zero, unit normals. Every pixel of every term
// image must be finite and ≥ 0, and the displayed colour in [0, 1].
//
// Two problems this fuzzer found are fixed and replayed from fuzz/regressions/fast/: float overflow
// (a 1e30 light on a colour of 1e30: ∞ · 0 = NaN) and a light 4e-23 from a point with subnormal
// coordinates (d² flushed to 0: ∞). Every pixel must now be finite, without exceptions.
#include <cmath>
#include <cstdio>
#include <string>

#include "byte_reader.hpp"
#include "fuzz_checks.hpp"
#include "lightlab/display.hpp"
#include "lightlab/render.hpp"
#include "lightlab/shade_explained.hpp"

#ifdef LIGHTLAB_HAVE_FAST
#include "lightlab/fast/register_fast_shader.hpp"
#endif

namespace fuzzcheck {

using namespace lightlab;

namespace {

[[noreturn]] void fail(const std::string& what) { throw Violation(what); }

std::string g(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
std::string g(const Vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
    return buf;
}

/// A finite float squeezed into [−limit, limit] (values beyond become ±limit: the extremes are kept).
double within(ByteReader& in, double limit) {
    const double v = in.finiteFloat();
    return std::clamp(v, -limit, limit);
}
double nonNegativeWithin(ByteReader& in, double limit) { return std::min(std::abs(double(in.finiteFloat())), limit); }
Vec3 position(ByteReader& in) { return {within(in, 1e15), within(in, 1e15), within(in, 1e15)}; }
Vec3 direction(ByteReader& in) { return normalizeOr(position(in), Vec3(0, 0, 1)); }
Color color(ByteReader& in) {
    return {nonNegativeWithin(in, 1e30), nonNegativeWithin(in, 1e30), nonNegativeWithin(in, 1e30)};
}
Attenuation attenuation(ByteReader& in) {
    Attenuation a{nonNegativeWithin(in, 1e15), nonNegativeWithin(in, 1e15), nonNegativeWithin(in, 1e15)};
    if (a.constant == 0 && a.linear == 0 && a.quadratic == 0) a.constant = 1;
    return a;
}

Light readLight(ByteReader& in) {
    switch (in.choice(3)) {
        case 0: {
            DirectionalLight d;
            d.direction = direction(in);
            d.intensity = color(in);
            return {"directional", d, true, {}};
        }
        case 1: {
            PointLight p;
            p.position = position(in);
            p.intensity = color(in);
            p.attenuation = attenuation(in);
            return {"point", p, true, {}};
        }
        default: {
            SpotLight s;
            s.position = position(in);
            s.axis = direction(in);
            s.cutoffDeg = std::fmod(std::abs(double(in.finiteFloat())), 180.0);
            if (!(s.cutoffDeg > 0)) s.cutoffDeg = 180;
            s.exponent = nonNegativeWithin(in, 1e9);
            s.intensity = color(in);
            s.attenuation = attenuation(in);
            return {"spot", s, true, {}};
        }
    }
}

}  // namespace

bool fastShadingAvailable() {
#ifdef LIGHTLAB_HAVE_FAST
    return true;
#else
    return false;
#endif
}

void checkFastShading(const std::uint8_t* data, std::size_t size) {
#ifdef LIGHTLAB_HAVE_FAST
    fast::registerFastShader();
    ByteReader in(data, size);
    Scene scene;
    scene.model = LightingModel(in.choice(3));
    scene.display = DisplayMode(in.choice(2));
    scene.ambient = color(in);
    scene.camera.position = position(in);
    scene.camera.target = scene.camera.position + direction(in);
    if (scene.camera.target == scene.camera.position) scene.camera.target = scene.camera.position + Vec3(0, 0, -1);
    scene.camera.viewer = in.choice(2) ? ViewerMode::Infinite : ViewerMode::Local;
    const int lights = 1 + in.choice(4);
    for (int j = 0; j < lights; ++j) scene.lights.push_back(readLight(in));
    const int objects = 1 + in.choice(3);
    for (int k = 0; k < objects; ++k) {
        SceneObject object;
        object.name = "object" + std::to_string(k);
        object.material.diffuse = color(in);
        object.material.specular = color(in);
        object.material.shininess = nonNegativeWithin(in, 1e9);
        scene.objects.push_back(object);
    }
    HitBuffer hits;
    hits.width = 1 + in.choice(16);
    hits.height = 1;
    for (int i = 0; i < hits.width; ++i) {
        PixelHit px;
        px.position = position(in);
        px.normal = direction(in);
        px.object = std::int32_t(in.choice(objects + 1)) - 1;  // -1: background
        hits.pixels.push_back(px);
    }
    for (lightlab::Term term :
         {lightlab::Term::Ambient, lightlab::Term::Diffuse, lightlab::Term::Specular, lightlab::Term::Total}) {
        RenderedImage image;
        try {
            image = renderImage(scene, hits, term, ShadingImpl::Fast);
        } catch (const std::exception& e) {
            fail(std::string("the fast path threw: ") + e.what());
        }
        for (std::size_t i = 0; i < image.linear.size(); ++i) {
            const Color& c = image.linear[i];
            std::string at = "pixel " + std::to_string(i) + " of the " + std::string(toString(term)) + " image (" +
                             g(c.r) + ", " + g(c.g) + ", " + g(c.b) + ")";
            if (hits.pixels[i].hit()) {  // say what shaded it, for whoever reads the failure
                const Material& m = scene.objects[std::size_t(hits.pixels[i].object)].material;
                at += " at " + g(hits.pixels[i].position) + ", n " + g(hits.pixels[i].normal) + "; camera at " +
                      g(scene.camera.position) + "; model " + std::string(toString(scene.model)) + ", r_d " +
                      g(m.diffuse.r) + ".., r_s " + g(m.specular.r) + ".., shininess " + g(m.shininess);
                for (const Light& light : scene.lights) at += "; " + describe(light);
            }
            if (!isFinite(c)) fail(at + " is not finite");
            if (minChannel(c) < 0) fail(at + " is negative");
            const Color shown = applyDisplay(scene.display, c);
            if (minChannel(shown) < 0 || maxChannel(shown) > 1) fail(at + " displays outside [0, 1]");
        }
    }
#else
    (void)data;
    (void)size;
#endif
}

}  // namespace fuzzcheck
