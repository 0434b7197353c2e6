// Spectra in scene files (spectrum_fields.hpp, docs/scene-format.md#spectra).
#include "spectrum_fields.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "lightlab/spectral/blackbody.hpp"
#include "lightlab/spectral/cgats_file.hpp"
#include "lightlab/spectral/colord_data.hpp"

namespace lightlab::detail {

namespace {

using OrderedJson = nlohmann::ordered_json;

/// The temperatures `lightlab check` accepts (docs/spectral.md#check): the CCT search's range.
constexpr double kMinKelvin = 1000, kMaxKelvin = 100000;

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
    return s;
}

/// A number as JSON writes it (shortest round trip): 2856, 6504.5.
std::string shortest(double v) {
    char buffer[64];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    return std::string(buffer, end);
}

const ColordData& data(FieldReader& r, const std::string& key) {
    try {
        return sharedColordData();
    } catch (const InputError& e) {
        r.fail(key, std::string("needs the CIE tables: ") + e.what());
    }
}

SceneSpectrum named(FieldReader& r, const std::string& key, const std::string& text, SpectrumUse use) {
    SceneSpectrum s;
    const bool emission = use == SpectrumUse::Emission;
    const std::string blackbody = "blackbody:";
    if (emission && text.rfind(blackbody, 0) == 0) {
        const std::string t = text.substr(blackbody.size());
        double kelvin = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), kelvin);
        if (ec != std::errc() || end != t.data() + t.size() || !(kelvin >= kMinKelvin && kelvin <= kMaxKelvin))
            r.fail(key,
                   "\"" + text + "\" is not a blackbody, expected \"blackbody:T\" with T in [1000, 100000] kelvin");
        s.source.kind = SpectrumSource::Kind::Blackbody;
        s.source.kelvin = kelvin;
        s.spectrum = blackbodySpectrum(kelvin);
        return s;
    }
    const ColordData& d = data(r, key);
    s.source.name = text;
    if (emission) {
        if (!isCieIlluminantName(text))
            r.fail(key, "\"" + text + "\" is not a CIE illuminant, expected one of " + joined(cieIlluminantNames()) +
                            ", \"blackbody:T\", {\"file\": ...} or {\"nm\": [...], \"values\": [...]}");
        s.spectrum = d.illuminant(text);
        return s;
    }
    try {
        s.spectrum = d.testColourSample(text);
    } catch (const InputError&) {
        r.fail(key, "\"" + text + "\" is not a test-colour sample, expected one of " + joined(testColourSampleNames()) +
                        ", {\"file\": ...} or {\"nm\": [...], \"values\": [...]}");
    }
    return s;
}

std::vector<double> numbers(FieldReader& r, const std::string& key) {
    const Json& v = r.raw(key);
    if (!v.is_array()) r.fail(key, describeValue(v) + " is a " + jsonTypeName(v) + ", expected an array of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_number())
            r.fail(key, describeValue(v[i]) + " at [" + std::to_string(i) + "] is a " + jsonTypeName(v[i]) +
                            ", expected a number");
        out.push_back(v[i].get<double>());
    }
    return out;
}

SceneSpectrum fromObject(FieldReader& r, const std::string& key, SpectrumUse use) {
    FieldReader o(r.raw(key), r.file(), r.pathOf(key));
    SceneSpectrum s;
    if (o.has("file")) {
        s.source.kind = SpectrumSource::Kind::File;
        s.source.file = o.string("file");
        s.source.sample = o.string("sample", "");
        o.finish("file, sample");
        std::filesystem::path path(s.source.file);
        if (path.is_relative()) path = std::filesystem::path(r.file()).parent_path() / path;
        std::vector<NamedSpectrum> sets;
        try {
            sets = spectraFromCgats(loadCgats(path.lexically_normal().string()), use);
        } catch (const InputError& e) {
            o.fail("file", "\"" + s.source.file + "\" cannot be used: " + e.what());
        }
        std::vector<std::string> names;
        for (const NamedSpectrum& n : sets) {
            names.push_back(n.name);
            if (n.name == s.source.sample || (s.source.sample.empty() && sets.size() == 1)) s.spectrum = n.spectrum;
        }
        if (s.spectrum.empty()) {
            if (s.source.sample.empty())
                o.fail("file", "\"" + s.source.file + "\" holds " + std::to_string(sets.size()) +
                                   " spectra, expected \"sample\" naming one of " + joined(names));
            o.fail("sample",
                   "\"" + s.source.sample + "\" is not in \"" + s.source.file + "\", expected one of " + joined(names));
        }
        return s;
    }
    if (o.has("nm") || o.has("values")) {
        s.source.kind = SpectrumSource::Kind::Inline;
        s.source.nm = numbers(o, "nm");
        s.source.values = numbers(o, "values");
        o.finish("nm, values");
        if (s.source.nm.size() != s.source.values.size())
            o.fail("values", std::to_string(s.source.values.size()) + " values for " +
                                 std::to_string(s.source.nm.size()) +
                                 " wavelengths, expected one value per wavelength");
        // The same checks as a file's samples; the message names the scene file and the field.
        s.spectrum = checkedSpectrum(s.source.nm, s.source.values, use, r.file(), r.pathOf(key));
        return s;
    }
    o.finish("file, sample, nm, values");
    r.fail(key, "{} names no spectrum, expected {\"file\": ...} or {\"nm\": [...], \"values\": [...]}");
}

WhiteBalance readWhiteBalance(FieldReader& r) {
    const std::string m = r.string("white_balance", "none");
    if (m == "none") return WhiteBalance::None;
    if (m == "von-kries") return WhiteBalance::VonKries;
    if (m == "bradford") return WhiteBalance::Bradford;
    r.fail("white_balance", "\"" + m + "\" is not a white balance, expected \"none\", \"von-kries\" or \"bradford\"");
}

bool isGrey(const Color& c) { return c.r == c.g && c.g == c.b; }

std::string rgbText(const Color& c) {
    std::string s = "[";
    s.append(shortest(c.r)).append(", ").append(shortest(c.g)).append(", ").append(shortest(c.b)).append("]");
    return s;
}

}  // namespace

SceneSpectrumPtr readSpectrum(FieldReader& r, const std::string& key, SpectrumUse use) {
    if (!r.has(key)) return nullptr;
    const Json& v = r.raw(key);
    if (v.is_string()) return std::make_shared<const SceneSpectrum>(named(r, key, v.get<std::string>(), use));
    if (v.is_object()) return std::make_shared<const SceneSpectrum>(fromObject(r, key, use));
    r.fail(key, describeValue(v) + " is a " + jsonTypeName(v) +
                    ", expected a name, {\"file\": ...} or {\"nm\": [...], \"values\": [...]}");
}

std::optional<SpectralSettings> readSpectralSettings(FieldReader& root) {
    if (!root.has("spectral")) return std::nullopt;
    FieldReader r(root.raw("spectral"), root.file(), root.pathOf("spectral"));
    SpectralSettings s;
    if (r.has("band_nm")) {
        const double nm = r.number("band_nm");
        if (nm != 1 && nm != 5 && nm != 10 && nm != 20)
            r.fail("band_nm", shortest(nm) + " is not a band width, expected 1, 5, 10 or 20 (nm)");
        s.band = BandWidth(int(nm));
    }
    s.whiteBalance = readWhiteBalance(r);
    s.adaptedTo = readSpectrum(r, "adapted_to", SpectrumUse::Emission);
    if (s.whiteBalance != WhiteBalance::None && !s.adaptedTo)
        r.fail("adapted_to",
               "missing, expected the illuminant the white balance adapts to (\"A\", \"blackbody:3000\", ...)");
    if (s.whiteBalance == WhiteBalance::None && s.adaptedTo)
        r.fail("adapted_to",
               "has no effect without a white balance, expected \"white_balance\": \"von-kries\" or \"bradford\"");
    s.ambient = readSpectrum(r, "ambient", SpectrumUse::Emission);
    r.finish("band_nm, white_balance, adapted_to, ambient");
    return s;
}

void finishSpectralScene(Scene& scene, const FieldReader& r) {
    bool any = scene.spectral.has_value();
    for (const Light& l : scene.lights) any = any || l.spectrum;
    for (const SceneObject& o : scene.objects) any = any || o.material.diffuseSpectrum || o.material.specularSpectrum;
    if (!any) return;
    if (!scene.spectral) scene.spectral = SpectralSettings{};
    const std::string why = " has no spectrum in a scene with spectra, expected a grey colour ";
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        if (l.spectrum) continue;
        const bool area = std::holds_alternative<AreaLight>(l.source);
        const Color c = lightColour(l);
        if (!isGrey(c))
            throw InputError(r.file(),
                             r.pathOf("lights") + "[" + std::to_string(i) + "]." + (area ? "radiance" : "intensity"),
                             rgbText(c) + why + "(it is then D65, the white of sRGB) or a \"spectrum\"");
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Material& m = scene.objects[i].material;
        const std::string path = r.pathOf("objects") + "[" + std::to_string(i) + "].material.";
        if (!m.diffuseSpectrum && !isGrey(m.diffuse))
            throw InputError(r.file(), path + "diffuse",
                             rgbText(m.diffuse) + why + "(a constant reflectance) or a \"diffuse_spectrum\"");
        if (!m.specularSpectrum && !isGrey(m.specular))
            throw InputError(r.file(), path + "specular",
                             rgbText(m.specular) + why + "(a constant reflectance) or a \"specular_spectrum\"");
    }
    if (!scene.spectral->ambient && !isGrey(scene.ambient))
        throw InputError(r.file(), r.pathOf("ambient"),
                         rgbText(scene.ambient) + why + "(it is then D65) or \"spectral\": {\"ambient\": ...}");
}

OrderedJson spectrumJson(const SceneSpectrum& s) {
    switch (s.source.kind) {
        case SpectrumSource::Kind::Named: return s.source.name;
        case SpectrumSource::Kind::Blackbody: return "blackbody:" + shortest(s.source.kelvin);
        case SpectrumSource::Kind::File: {
            OrderedJson j{{"file", s.source.file}};
            if (!s.source.sample.empty()) j["sample"] = s.source.sample;
            return j;
        }
        case SpectrumSource::Kind::Inline: return OrderedJson{{"nm", s.source.nm}, {"values", s.source.values}};
    }
    return nullptr;
}

OrderedJson spectralSettingsJson(const SpectralSettings& s) {
    OrderedJson j;
    j["band_nm"] = static_cast<int>(s.band);
    if (s.whiteBalance != WhiteBalance::None) {
        j["white_balance"] = s.whiteBalance == WhiteBalance::VonKries ? "von-kries" : "bradford";
        if (s.adaptedTo) j["adapted_to"] = spectrumJson(*s.adaptedTo);
    }
    if (s.ambient) j["ambient"] = spectrumJson(*s.ambient);
    return j;
}

}  // namespace lightlab::detail
