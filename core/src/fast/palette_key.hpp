#pragma once
// What a scene's spectral palette (E34, docs/spectral.md#scenes) is made from: when a frame's inputs
// equal the previous frame's, its palette is the same, and the fast path keeps it instead of sampling
// every spectrum again (on S1-spectral that set-up is a few per cent of a 2 ms frame).
#include <vector>

#include "lightlab/scene.hpp"

namespace lightlab::fast {

struct PaletteKey {
    BandWidth band = BandWidth::Nm1;
    WhiteBalance whiteBalance = WhiteBalance::None;
    // The spectra are held, not only compared by address: one freed and another made at the same
    // address cannot pass for it.
    SceneSpectrumPtr adaptedTo, ambientSpectrum;
    Color ambient;
    std::vector<SceneSpectrumPtr> lightSpectra, diffuseSpectra, specularSpectra;
    std::vector<Color> lightColours, diffuse, specular;
    bool operator==(const PaletteKey&) const = default;
};

/// The palette's inputs of a scene with spectra: SpectralFrame reads exactly these.
inline PaletteKey paletteKeyOf(const Scene& scene) {
    PaletteKey k;
    const SpectralSettings& s = *scene.spectral;
    k.band = s.band;
    k.whiteBalance = s.whiteBalance;
    k.adaptedTo = s.adaptedTo;
    k.ambientSpectrum = s.ambient;
    k.ambient = scene.ambient;
    for (const Light& light : scene.lights) {
        k.lightSpectra.push_back(light.spectrum);
        k.lightColours.push_back(lightColour(light));
    }
    for (const SceneObject& o : scene.objects) {
        k.diffuseSpectra.push_back(o.material.diffuseSpectrum);
        k.specularSpectra.push_back(o.material.specularSpectrum);
        k.diffuse.push_back(o.material.diffuse);
        k.specular.push_back(o.material.specular);
    }
    return k;
}

}  // namespace lightlab::fast
