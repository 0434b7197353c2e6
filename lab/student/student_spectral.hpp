#pragma once
// Student mode on a scene with spectra (E34, docs/spectral.md#scenes). Core shades such a scene as
//   RGB = a A_m + Σ_j (w_dj D_jm + w_sj S_jm)
// with the geometric weights w from its geometric twin (every light colour, r_d, r_s and I_a 1) and
// the integrated colours D_jm, S_jm, A_m of r_d Î_j, r_s Î_j and r_d Î_a. Student mode takes those
// colours from the student's ex14 (spectrumToXyz, then xyzToLinearSrgb after core's white balance) and
// the weights from the student's other exercises on the twin: light j's terms at object m are the RGB
// model's with r_d = D_jm, r_s = S_jm and I_j = the twin's.
#include <optional>
#include <vector>

#include "exercise_bridge.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/shade_result.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab::student {

/// Decided once per scene; inactive for a scene without spectra.
struct SpectralPlan {
    bool active = false;
    Scene geometric;  ///< geometricScene(scene): what the other exercises shade
    std::size_t objects = 0;
    /// The colours the image uses, [j * objects + m] and [m]: the student's ex14 where it is
    /// implemented, else core's (SpectralPalette).
    std::vector<Color> diffuse, specular, ambient;
    std::optional<SpectralPalette> core;  ///< core's own colours, for the inspector and the reference
    bool fromStudent = false;             ///< ex14 gave every colour
    const Color& diffuseOf(int light, int object) const { return diffuse[index(light, object)]; }
    const Color& specularOf(int light, int object) const { return specular[index(light, object)]; }
    std::size_t index(int light, int object) const { return std::size_t(light) * objects + std::size_t(object); }
};

/// The plan of a scene: inactive without spectra. Throws InputError when colord's data are missing.
SpectralPlan planSpectral(const Scene&, IssueLog&);

/// Core's reference at a point of a scene with spectra in the terms student mode compares: the
/// explained path on the geometric twin, each light's terms times core's integrated colours (E34).
ShadeResult spectralReference(const SpectralPlan&, const SurfacePointT<double>& twinPoint, int object,
                              DisplayMode display);

/// The object a point's material belongs to (the first with an equal material), or −1.
int objectWithMaterial(const Scene&, const Material&);

}  // namespace lightlab::student
