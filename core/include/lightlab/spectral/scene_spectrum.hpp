#pragma once
/// \file scene_spectrum.hpp
/// Spectra in a scene file (docs/scene-format.md#spectra): a light's emission I(λ), a material's
/// diffuse and specular reflectance r_d(λ), r_s(λ), the ambient light's I_a(λ), and the scene's
/// spectral settings (band width, white balance). Each spectrum keeps how the file wrote it, so that
/// the scene writer gives it back as written (a name, a blackbody temperature, a file or inline samples).
#include <memory>
#include <string>
#include <vector>

#include "lightlab/spectral/colorimetry.hpp"
#include "lightlab/spectral/spectrum.hpp"

namespace lightlab {

/// How a scene file names a spectrum.
struct SpectrumSource {
    enum class Kind {
        Named,      ///< a CIE illuminant (lights) or a test-colour sample TCS01 ... TCS14 (materials)
        Blackbody,  ///< "blackbody:T", Planck's law at T kelvin (E26)
        File,       ///< {"file": "lamp.sp", "sample": "name"}: one set of a CGATS file
        Inline      ///< {"nm": [...], "values": [...]}
    };
    Kind kind = Kind::Named;
    std::string name;                ///< Named
    double kelvin = 0;               ///< Blackbody
    std::string file;                ///< File: as written in the scene (relative to the scene file's folder)
    std::string sample;              ///< File: the set's SAMPLE_ID ("" when the file has one set)
    std::vector<double> nm, values;  ///< Inline
};

/// A spectrum of the scene: as written, and the samples it stands for.
struct SceneSpectrum {
    SpectrumSource source;
    Spectrum spectrum;
};
using SceneSpectrumPtr = std::shared_ptr<const SceneSpectrum>;

/// The scene's `spectral` settings (docs/scene-format.md#spectra). A scene has them when it has any
/// spectrum or a `spectral` object; then it is shaded per wavelength (E34).
struct SpectralSettings {
    BandWidth band = BandWidth::Nm1;                 ///< the step of the sums (E28)
    WhiteBalance whiteBalance = WhiteBalance::None;  ///< adaptation to `adaptedTo` (E30)
    SceneSpectrumPtr adaptedTo;                      ///< the illuminant the eye is adapted to (with a white balance)
    SceneSpectrumPtr ambient;                        ///< I_a(λ); none: D65 (sRGB's white)
};

/// The CIE tables (colordDataDir()), read once per process and shared. Throws InputError when the
/// data are missing.
const ColordData& sharedColordData();

}  // namespace lightlab
