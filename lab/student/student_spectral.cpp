// Student mode's integrated colours of a scene with spectra (student_spectral.hpp, E34).
#include "student_spectral.hpp"

#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/scene_spectrum.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab::student {

namespace {

std::vector<float> toFloats(const std::vector<double>& v) { return {v.begin(), v.end()}; }

/// What ex14 needs of a frame: its colour-matching functions at the frame's wavelengths, in float.
exercise::ColourMatching sampledCmf(const SpectralFrame& frame) {
    const ColourMatchingFunctions& cmf = sharedColordData().cmf();
    exercise::ColourMatching m;
    for (double nm : frame.wavelengthsNm()) {
        m.xBar.push_back(float(cmf.x.at(nm)));
        m.yBar.push_back(float(cmf.y.at(nm)));
        m.zBar.push_back(float(cmf.z.at(nm)));
    }
    return m;
}

/// One integrated colour with the student's ex14 (core's step where a function is missing):
/// XYZ = xyz · lightY / 100 is E28's sum on the scale of Î (white Y = 1, E34), then core's white
/// balance, then xyzToLinearSrgb on the scale white Y = 100.
struct Integrated {
    Color rgb;
    bool fromStudent = false;
};
Integrated integrate(const SpectralFrame& frame, const exercise::ColourMatching& cmf, const Mat3& whiteBalance,
                     bool balanced, const std::vector<double>& reflectance, const std::vector<double>& light,
                     IssueLog& log) {
    const auto surface = attempt(Exercise::SpectralColour, log, [&] {
        return exercise::spectrumToXyz(toFloats(light), toFloats(reflectance), cmf, float(stepNm(frame.band())));
    });
    Xyz xyz = frame.xyzOfProduct(reflectance, light);
    if (surface)
        xyz = {double(surface->xyz.x) * surface->lightY / 100, double(surface->xyz.y) * surface->lightY / 100,
               double(surface->xyz.z) * surface->lightY / 100};
    if (balanced) xyz = whiteBalance.apply(xyz);
    const exercise::Vec3 in(float(100 * xyz.X), float(100 * xyz.Y), float(100 * xyz.Z));
    const auto rgb = attempt(Exercise::SpectralColour, log, [&] { return exercise::xyzToLinearSrgb(in); });
    Integrated result;
    if (rgb) {
        result.rgb = toColor(*rgb);
    } else {
        const Xyz c = xyzToLinearSrgbMatrix().apply(xyz);
        result.rgb = {c.X, c.Y, c.Z};
    }
    result.fromStudent = surface && rgb;
    return result;
}

}  // namespace

SpectralPlan planSpectral(const Scene& scene, IssueLog& log) {
    SpectralPlan plan;
    if (!isSpectral(scene)) return plan;
    plan.active = true;
    plan.geometric = geometricScene(scene);
    const SpectralFrame frame(scene);
    plan.core.emplace(frame);
    const exercise::ColourMatching cmf = sampledCmf(frame);
    // frame.xyzToRgb() is E29's matrix after the white balance (E30): the balance alone is M⁻¹ · that.
    const bool balanced = scene.spectral->whiteBalance != WhiteBalance::None;
    const Mat3 whiteBalance = inverse(xyzToLinearSrgbMatrix()) * frame.xyzToRgb();
    const std::size_t lights = frame.lightCount(), objects = frame.objectCount();
    plan.objects = objects;
    plan.diffuse.resize(lights * objects);
    plan.specular.resize(lights * objects);
    plan.fromStudent = true;
    auto take = [&](Color& to, const Integrated& c) {
        to = c.rgb;
        plan.fromStudent = plan.fromStudent && c.fromStudent;
    };
    for (std::size_t m = 0; m < objects; ++m) {
        const int object = int(m);
        plan.ambient.emplace_back();
        take(plan.ambient.back(),
             integrate(frame, cmf, whiteBalance, balanced, frame.diffuse(object), frame.ambient(), log));
        for (std::size_t j = 0; j < lights; ++j) {
            const int light = int(j);
            const std::size_t k = plan.index(light, object);
            take(plan.diffuse[k],
                 integrate(frame, cmf, whiteBalance, balanced, frame.diffuse(object), frame.light(light), log));
            take(plan.specular[k],
                 integrate(frame, cmf, whiteBalance, balanced, frame.specular(object), frame.light(light), log));
        }
    }
    return plan;
}

ShadeResult spectralReference(const SpectralPlan& plan, const SurfacePointT<double>& twinPoint, int object,
                              DisplayMode display) {
    // The twin's terms are the weights w (the same in every channel): times core's colours (E34).
    return withSpectralColours(shadeExplained(plan.geometric, twinPoint), *plan.core, object, display);
}

int objectWithMaterial(const Scene& scene, const Material& m) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Material& o = scene.objects[i].material;
        if (o.diffuse == m.diffuse && o.specular == m.specular && o.shininess == m.shininess &&
            o.diffuseSpectrum == m.diffuseSpectrum && o.specularSpectrum == m.specularSpectrum)
            return int(i);
    }
    return -1;
}

}  // namespace lightlab::student
