// S1-spectral at each band width and in its RGB model against the explained path per wavelength at
// 1 nm: ΔE00 against run time (docs/performance.md#spectral).
#include "spectral_bands.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "lightlab/display.hpp"
#include "lightlab/errors.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene_io.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/ciede2000.hpp"
#include "lightlab/spectral/colorimetry.hpp"
#include "lightlab/spectral/spectral_shading.hpp"
#include "measure.hpp"
#include "plots.hpp"

namespace lightlab::bench {

namespace {

/// CIELAB of a linear sRGB colour against sRGB's white (D65, Y = 1): the inverse of E29.
Lab labOfLinearSrgb(const Color& c) {
    static const Mat3 toXyz = inverse(xyzToLinearSrgbMatrix());
    const Xyz xyz = toXyz.apply({c.r, c.g, c.b});
    return labFromXyz(xyz, toXyz.apply({1, 1, 1}));
}

Color toColor(const LinearRgb& c) { return {c.r, c.g, c.b}; }

}  // namespace

double BandRow::nsPerPixelLight() const {
    const double pixelLights = double(coveredPixels) * double(lights);
    return pixelLights > 0 ? secondsPerFrame * 1e9 / pixelLights : 0;
}

Scene rgbModelOf(const Scene& spectralScene) {
    const ColordData& colord = sharedColordData();
    const SampledObserver observer(colord.cmf(), BandWidth::Nm1);
    const Spectrum d65 = colord.illuminant("D65");
    Scene rgb = spectralScene;
    rgb.spectral.reset();
    rgb.variants.clear();
    for (Light& light : rgb.lights) {
        // lightXyz has Y = 100, which linear sRGB shows as luminance 1.
        const Color unit =
            toColor(linearSrgbFromXyz(lightXyz(light.spectrum ? light.spectrum->spectrum : d65, observer)));
        setLightColour(light, unit * luminanceOf(lightColour(light)));
        light.spectrum.reset();
    }
    const Spectrum& ambient =
        spectralScene.spectral && spectralScene.spectral->ambient ? spectralScene.spectral->ambient->spectrum : d65;
    rgb.ambient = toColor(linearSrgbFromXyz(lightXyz(ambient, observer))) * luminanceOf(spectralScene.ambient);
    for (SceneObject& o : rgb.objects) {
        Material& m = o.material;
        if (m.diffuseSpectrum)
            m.diffuse = toColor(linearSrgbFromXyz(surfaceXyz(m.diffuseSpectrum->spectrum, d65, observer)));
        if (m.specularSpectrum)
            m.specular = toColor(linearSrgbFromXyz(surfaceXyz(m.specularSpectrum->spectrum, d65, observer)));
        m.diffuseSpectrum.reset();
        m.specularSpectrum.reset();
    }
    return rgb;
}

std::vector<BandRow> measureBandWidths(const std::string& sceneFile, int size, int samples) {
    Scene scene = loadScene(sceneFile);
    if (!scene.spectral) throw InputError(sceneFile, "spectral", "the band-width study needs a scene with spectra");
    const HitBuffer hits = traceHitBuffer(scene, size, size);
    std::vector<Color> reference, other;
    scene.spectral->band = BandWidth::Nm1;
    shadeBufferExplained(scene, hits, Term::Total, reference);
    auto measure = [&](const std::string& model, int bandNm, const Scene& shaded) {
        BandRow row;
        row.model = model;
        row.bandNm = bandNm;
        row.width = row.height = size;
        row.coveredPixels = hits.coveredPixels();
        row.lights = shaded.lights.size();
        row.secondsPerFrame =
            timeFrames([&] { shadeBufferExplained(shaded, hits, Term::Total, other); }, samples, 0, false)
                .medianSeconds;
        double sum = 0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
            if (!hits.pixels[i].hit()) continue;
            // What is shown: the linear colours after the display step (clamp).
            const double d = deltaE2000(labOfLinearSrgb(applyDisplay(DisplayMode::Clamp, other[i])),
                                        labOfLinearSrgb(applyDisplay(DisplayMode::Clamp, reference[i])));
            sum += d;
            row.maxDeltaE = std::max(row.maxDeltaE, d);
            ++n;
        }
        row.meanDeltaE = n ? sum / double(n) : 0;
        return row;
    };
    std::vector<BandRow> rows;
    for (const BandWidth band : {BandWidth::Nm1, BandWidth::Nm5, BandWidth::Nm10, BandWidth::Nm20}) {
        scene.spectral->band = band;
        rows.push_back(measure("spectral", int(band), scene));
    }
    rows.push_back(measure("rgb", 0, rgbModelOf(scene)));
    return rows;
}

std::vector<std::string> bandWidthLines(const std::vector<BandRow>& rows) {
    std::vector<std::string> lines;
    for (const BandRow& r : rows) {
        char what[32], line[200];
        if (r.model == "rgb")
            std::snprintf(what, sizeof what, "in RGB");
        else
            std::snprintf(what, sizeof what, "at %2d nm", r.bandNm);
        std::snprintf(line, sizeof line,
                      "S1-spectral %s against 1 nm (%dx%d): dE00 mean %.3f, max %.3f; %.1f ns per pixel-light", what,
                      r.width, r.height, r.meanDeltaE, r.maxDeltaE, r.nsPerPixelLight());
        lines.push_back(line);
    }
    return lines;
}

void writeBandCsv(const std::string& file, const std::vector<BandRow>& rows) {
    std::ofstream out(file);
    if (!out) throw InputError(file, "--csv", "cannot write the band-width table there");
    out << "scene,model,band_nm,width,height,covered_pixels,lights,seconds_per_frame,ns_per_pixel_light,"
           "mean_delta_e00,max_delta_e00\n";
    for (const BandRow& r : rows)
        out << "S1-spectral," << r.model << "," << r.bandNm << "," << r.width << "," << r.height << ","
            << r.coveredPixels << "," << r.lights << "," << r.secondsPerFrame << "," << r.nsPerPixelLight() << ","
            << r.meanDeltaE << "," << r.maxDeltaE << "\n";
}

void writeBandPlot(const std::string& file, const std::string& title, const std::vector<BandRow>& rows) {
    std::vector<ParetoPoint> points;
    for (const BandRow& r : rows)
        points.push_back({r.model == "rgb" ? "RGB model" : "spectral, " + std::to_string(r.bandNm) + " nm",
                          r.model == "rgb" ? "fast" : "explained", r.nsPerPixelLight(), r.meanDeltaE});
    ParetoLabels labels;
    labels.xAxis = "time: nanoseconds per pixel-light (explained path, wall clock, all threads)";
    labels.yAxis = "error: mean CIEDE2000 of the shown colour against the spectral model at 1 nm (log)";
    labels.footnote = "S1-spectral, covered pixels, colours after the display step (clamp). Log-log.";
    labels.legend = {{"explained", "spectral model, per wavelength"}, {"fast", "RGB model"}};
    writeParetoPlot(file, title, points, labels);
}

}  // namespace lightlab::bench
