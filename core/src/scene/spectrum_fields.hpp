#pragma once
// The spectral fields of a scene file (docs/scene-format.md#spectra): a light's `spectrum`, a
// material's `diffuse_spectrum` and `specular_spectrum`, the scene's `spectral` object; reading them
// through FieldReader (every error names file, field and value) and writing them back as written.
#include <nlohmann/json.hpp>

#include "field_reader.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/spectral/spectral_table.hpp"

namespace lightlab::detail {

/// The spectrum in field `key` (absent: nullptr). A name (a CIE illuminant for Emission, TCS01 ...
/// TCS14 for Reflectance), "blackbody:T" (Emission, T in [1000, 100000] K), {"file", "sample"} or
/// {"nm", "values"}. A relative file is found next to the scene file.
SceneSpectrumPtr readSpectrum(FieldReader& r, const std::string& key, SpectrumUse use);

/// The scene's `spectral` object (absent: nullopt).
std::optional<SpectralSettings> readSpectralSettings(FieldReader& r);

/// After the scene is read: a scene with any spectrum gets spectral settings (the defaults when it has
/// no `spectral` object), and then every colour without a spectrum must be grey (a light's intensity,
/// a material's diffuse and specular, the ambient light). `r` is the scene's reader, for the paths.
void finishSpectralScene(Scene& scene, const FieldReader& r);

/// As the scene file wrote it.
nlohmann::ordered_json spectrumJson(const SceneSpectrum& s);
nlohmann::ordered_json spectralSettingsJson(const SpectralSettings& s);

}  // namespace lightlab::detail
