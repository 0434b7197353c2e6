// The model per wavelength and its integrated colours (spectral_shading.hpp, E34).
#include "lightlab/spectral/spectral_shading.hpp"

#include <stdexcept>

#include "lightlab/display.hpp"
#include "lightlab/parallel.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/scene_spectrum.hpp"

namespace lightlab {

namespace {

/// CIE D65, the white of sRGB: the spectrum of a light or ambient light given without one.
const Spectrum& d65() {
    static const Spectrum s = sharedColordData().illuminant("D65");
    return s;
}

std::vector<double> sampled(const Spectrum& s, const std::vector<double>& nm) {
    std::vector<double> v(nm.size());
    for (std::size_t i = 0; i < nm.size(); ++i) v[i] = s.at(nm[i]);
    return v;
}

/// Î = k S / Σ S ȳ Δλ: the light's luminance is k at every band width (E34).
std::vector<double> normalisedLight(const Spectrum& s, double k, const std::vector<double>& nm,
                                    const std::vector<double>& yBar) {
    std::vector<double> v = sampled(s, nm);
    double y = 0;
    for (std::size_t i = 0; i < v.size(); ++i) y += v[i] * yBar[i];
    if (!(y > 0)) throw std::invalid_argument("SpectralFrame: a light has no luminous power in 380-780 nm");
    for (double& x : v) x *= k / y;
    return v;
}

std::vector<double> reflectance(const SceneSpectrumPtr& spectrum, const Color& grey, const std::vector<double>& nm) {
    if (spectrum) return sampled(spectrum->spectrum, nm);
    return std::vector<double>(nm.size(), luminanceOf(grey));
}

Color toColor(const Xyz& c) { return {c.X, c.Y, c.Z}; }

}  // namespace

double luminanceOf(const Color& c) {
    static const Mat3 rgbToXyz = inverse(xyzToLinearSrgbMatrix());
    return rgbToXyz.m[1][0] * c.r + rgbToXyz.m[1][1] * c.g + rgbToXyz.m[1][2] * c.b;
}

SpectralFrame::SpectralFrame(const Scene& scene) {
    if (!scene.spectral) throw std::invalid_argument("SpectralFrame: the scene has no spectral settings");
    const SpectralSettings& settings = *scene.spectral;
    band_ = settings.band;
    const SampledObserver observer(sharedColordData().cmf(), band_);
    nm_ = observer.wavelengthsNm();
    const Spectrum& cmfX = sharedColordData().cmf().x;
    const Spectrum& cmfY = sharedColordData().cmf().y;
    const Spectrum& cmfZ = sharedColordData().cmf().z;
    const double step = stepNm(band_);
    x_ = sampled(cmfX, nm_);
    y_ = sampled(cmfY, nm_);
    z_ = sampled(cmfZ, nm_);
    for (std::size_t i = 0; i < nm_.size(); ++i) {
        x_[i] *= step;
        y_[i] *= step;
        z_[i] *= step;
    }
    for (const Light& light : scene.lights) {
        const double k = luminanceOf(lightColour(light));
        lights_.push_back(normalisedLight(light.spectrum ? light.spectrum->spectrum : d65(), k, nm_, y_));
    }
    ambient_ =
        normalisedLight(settings.ambient ? settings.ambient->spectrum : d65(), luminanceOf(scene.ambient), nm_, y_);
    for (const SceneObject& o : scene.objects) {
        diffuse_.push_back(reflectance(o.material.diffuseSpectrum, o.material.diffuse, nm_));
        specular_.push_back(reflectance(o.material.specularSpectrum, o.material.specular, nm_));
    }
    // The white balance takes the adapted white to sRGB's D65 white (E30); then XYZ to sRGB (E29).
    Mat3 adaptation = chromaticAdaptation({1, 1, 1}, {1, 1, 1}, WhiteBalance::None);
    if (settings.whiteBalance != WhiteBalance::None && settings.adaptedTo) {
        const Xyz from = xyzOf(normalisedLight(settings.adaptedTo->spectrum, 1.0, nm_, y_));
        adaptation = chromaticAdaptation(from, xyzFromChromaticity({0.3127, 0.3290}, 1.0), settings.whiteBalance);
    }
    toRgb_ = xyzToLinearSrgbMatrix() * adaptation;
}

Xyz SpectralFrame::xyzOf(const std::vector<double>& v) const {
    Xyz s;
    for (std::size_t i = 0; i < nm_.size(); ++i) {
        s.X += v[i] * x_[i];
        s.Y += v[i] * y_[i];
        s.Z += v[i] * z_[i];
    }
    return s;
}

Xyz SpectralFrame::xyzOfProduct(const std::vector<double>& a, const std::vector<double>& b) const {
    Xyz s;
    for (std::size_t i = 0; i < nm_.size(); ++i) {
        const double v = a[i] * b[i];
        s.X += v * x_[i];
        s.Y += v * y_[i];
        s.Z += v * z_[i];
    }
    return s;
}

Color SpectralFrame::rgbOf(const Xyz& xyz) const { return toColor(toRgb_.apply(xyz)); }

Scene geometricScene(const Scene& scene) {
    Scene g = scene;
    g.spectral.reset();
    g.variants.clear();
    const Color one(1, 1, 1), zero(0, 0, 0);
    for (Light& light : g.lights) {
        setLightColour(light, luminanceOf(lightColour(light)) != 0 ? one : zero);
        light.spectrum.reset();
    }
    for (SceneObject& o : g.objects) {
        Material& m = o.material;
        bool specular = false;
        if (m.specularSpectrum) {
            for (double v : m.specularSpectrum->spectrum.values()) specular = specular || v != 0;
        } else {
            specular = luminanceOf(m.specular) != 0;
        }
        m.diffuse = one;
        m.specular = specular ? one : zero;
        m.diffuseSpectrum.reset();
        m.specularSpectrum.reset();
    }
    g.ambient = luminanceOf(scene.ambient) != 0 ? one : zero;
    return g;
}

SpectralPalette::SpectralPalette(const SpectralFrame& frame) {
    const std::size_t lights = frame.lightCount(), objects = frame.objectCount();
    objects_ = objects;
    d_.resize(lights * objects);
    s_.resize(lights * objects);
    for (std::size_t m = 0; m < objects; ++m) {
        a_.push_back(frame.rgbOf(frame.xyzOfProduct(frame.diffuse(int(m)), frame.ambient())));
        for (std::size_t j = 0; j < lights; ++j) {
            d_[j * objects + m] = frame.rgbOf(frame.xyzOfProduct(frame.diffuse(int(m)), frame.light(int(j))));
            s_[j * objects + m] = frame.rgbOf(frame.xyzOfProduct(frame.specular(int(m)), frame.light(int(j))));
        }
    }
}

ShadeResult withSpectralColours(ShadeResult r, const SpectralPalette& palette, int object, DisplayMode display) {
    r.ambient = palette.ambient(object) * r.ambient.r;
    r.diffuseSum = r.specularSum = Color(0, 0, 0);
    for (LightTermsT<double>& t : r.lights) {
        t.diffuse = palette.diffuse(t.lightIndex, object) * t.diffuse.r;
        t.specular = palette.specular(t.lightIndex, object) * t.specular.r;
        r.diffuseSum += t.diffuse;
        r.specularSum += t.specular;
    }
    r.total = r.ambient + r.diffuseSum + r.specularSum;
    r.displayed = applyDisplay(display, r.total);
    return r;
}

SpectralShade shadeSpectral(const SpectralFrame& frame, const ShadeResult& geometric, int object) {
    const std::size_t n = frame.wavelengthsNm().size();
    const std::vector<double>& rd = frame.diffuse(object);
    const std::vector<double>& rs = frame.specular(object);
    SpectralShade s;
    s.ambient.assign(n, 0.0);
    s.diffuse.assign(n, 0.0);
    s.specular.assign(n, 0.0);
    s.total.assign(n, 0.0);
    // E34 at each λ_i: a r_d Î_a + Σ_j (w_dj r_d + w_sj r_s) Î_j.
    const double a = geometric.ambient.r;
    const std::vector<double>& ia = frame.ambient();
    for (std::size_t i = 0; i < n; ++i) s.ambient[i] = a * rd[i] * ia[i];
    for (const LightTermsT<double>& t : geometric.lights) {
        const std::vector<double>& ij = frame.light(t.lightIndex);
        const double wd = t.diffuse.r, ws = t.specular.r;
        for (std::size_t i = 0; i < n; ++i) {
            s.diffuse[i] += wd * rd[i] * ij[i];
            s.specular[i] += ws * rs[i] * ij[i];
        }
    }
    for (std::size_t i = 0; i < n; ++i) s.total[i] = s.ambient[i] + s.diffuse[i] + s.specular[i];
    s.xyzAmbient = frame.xyzOf(s.ambient);
    s.xyzDiffuse = frame.xyzOf(s.diffuse);
    s.xyzSpecular = frame.xyzOf(s.specular);
    s.xyzTotal = frame.xyzOf(s.total);
    s.rgbAmbient = frame.rgbOf(s.xyzAmbient);
    s.rgbDiffuse = frame.rgbOf(s.xyzDiffuse);
    s.rgbSpecular = frame.rgbOf(s.xyzSpecular);
    s.rgbTotal = frame.rgbOf(s.xyzTotal);
    return s;
}

Color shadeSpectralTerm(const SpectralFrame& frame, const ShadeResult& geometric, int object, Term term) {
    // Only the wanted term's radiance, summed per wavelength (E34).
    const std::size_t n = frame.wavelengthsNm().size();
    const std::vector<double>& rd = frame.diffuse(object);
    const std::vector<double>& rs = frame.specular(object);
    std::vector<double> radiance(n, 0.0);
    if (term == Term::Ambient || term == Term::Total) {
        const double a = geometric.ambient.r;
        const std::vector<double>& ia = frame.ambient();
        if (a != 0)
            for (std::size_t i = 0; i < n; ++i) radiance[i] += a * rd[i] * ia[i];
    }
    const bool diffuse = term == Term::Diffuse || term == Term::Total;
    const bool specular = term == Term::Specular || term == Term::Total;
    for (const LightTermsT<double>& t : geometric.lights) {
        const double wd = diffuse ? t.diffuse.r : 0.0, ws = specular ? t.specular.r : 0.0;
        if (wd == 0 && ws == 0) continue;
        const std::vector<double>& ij = frame.light(t.lightIndex);
        for (std::size_t i = 0; i < n; ++i) radiance[i] += (wd * rd[i] + ws * rs[i]) * ij[i];
    }
    return frame.rgbOf(frame.xyzOf(radiance));
}

Color paletteTerm(const SpectralPalette& palette, const ShadeResult& geometric, int object, Term term) {
    Color c(0, 0, 0);
    if (term == Term::Ambient || term == Term::Total) c += palette.ambient(object) * geometric.ambient.r;
    for (const LightTermsT<double>& t : geometric.lights) {
        if (term == Term::Diffuse || term == Term::Total) c += palette.diffuse(t.lightIndex, object) * t.diffuse.r;
        if (term == Term::Specular || term == Term::Total) c += palette.specular(t.lightIndex, object) * t.specular.r;
    }
    return c;
}

void shadeBufferSpectral(const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out) {
    const SpectralFrame frame(scene);
    const Scene geometric = geometricScene(scene);
    out.assign(hits.pixels.size(), scene.background);
    parallelFor(hits.pixels.size(), 1024, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const PixelHit& px = hits.pixels[i];
            if (!px.hit()) continue;
            const std::size_t object = std::size_t(px.object);
            const SurfacePointT<double> point{px.position, px.normal, geometric.objects[object].material};
            out[i] = shadeSpectralTerm(frame, shadeExplained(geometric, point), int(object), term);
        }
    });
}

}  // namespace lightlab
