// colord-data's CIE tables (colord_data.hpp, docs/spectral.md#data).
#include "lightlab/spectral/colord_data.hpp"

#include <cctype>
#include <cstdlib>

#include "lightlab/errors.hpp"

namespace lightlab {

namespace {

const char* kInstallHint =
    "install the Debian package colord-data (bash run.sh deps does), or set LIGHTLAB_COLORD_DIR to a folder "
    "with colord's cmf/, illuminant/ and ref/ folders";

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::toupper((unsigned char)c));
    return out;
}

std::vector<NamedSpectrum> readTable(const std::filesystem::path& dir, const std::string& relative, SpectrumUse use,
                                     std::size_t expectedSets, const std::string& what) {
    const std::filesystem::path path = dir / relative;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path.string(), "", "no such file (" + what + " from colord-data); " + kInstallHint);
    std::vector<NamedSpectrum> sets = spectraFromCgats(loadCgats(path.string()), use);
    if (expectedSets != 0 && sets.size() != expectedSets)
        throw InputError(
            path.string(), "",
            std::to_string(sets.size()) + " data set(s); expected " + std::to_string(expectedSets) + " (" + what + ")");
    return sets;
}

}  // namespace

std::filesystem::path colordDataDir() {
    const char* env = std::getenv("LIGHTLAB_COLORD_DIR");
    const bool fromEnv = env && *env;
    const std::filesystem::path dir = fromEnv ? std::filesystem::path(env) : std::filesystem::path("/usr/share/colord");
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw InputError(
            dir.string(), fromEnv ? "LIGHTLAB_COLORD_DIR" : "",
            std::string("the colord data folder does not exist (the CIE tables are read from it); ") + kInstallHint);
    return dir;
}

const std::vector<std::string>& cieIlluminantNames() {
    static const std::vector<std::string> names = {"A",  "D50", "D65", "E",  "F1", "F2",  "F3",  "F4",
                                                   "F5", "F6",  "F7",  "F8", "F9", "F10", "F11", "F12"};
    return names;
}

const std::vector<std::string>& testColourSampleNames() {
    static const std::vector<std::string> names = {"TCS01", "TCS02", "TCS03", "TCS04", "TCS05", "TCS06", "TCS07",
                                                   "TCS08", "TCS09", "TCS10", "TCS11", "TCS12", "TCS13", "TCS14"};
    return names;
}

bool isCieIlluminantName(std::string_view name) {
    const std::string u = upper(name);
    for (const auto& n : cieIlluminantNames())
        if (n == u) return true;
    return false;
}

ColordData ColordData::open() { return openAt(colordDataDir()); }

ColordData ColordData::openAt(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw InputError(dir.string(), "", std::string("the colord data folder does not exist; ") + kInstallHint);
    ColordData d;
    d.dir_ = dir;
    auto cmf = readTable(dir, "cmf/CIE1931-2deg-XYZ.cmf", SpectrumUse::ColourMatching, 3,
                         "the CIE 1931 2° colour-matching functions x̄, ȳ, z̄");
    d.cmf_ = {cmf[0].spectrum, cmf[1].spectrum, cmf[2].spectrum};
    auto basis =
        readTable(dir, "ref/CIE-1986-daylight-SPD.cmf", SpectrumUse::Basis, 3, "the CIE daylight basis S0, S1, S2");
    d.daylight_ = {basis[0].spectrum, basis[1].spectrum, basis[2].spectrum};
    const std::string tcsFile = (dir / "ref/CIE-TCS.sp").string();
    auto tcs = readTable(dir, "ref/CIE-TCS.sp", SpectrumUse::Reflectance, 0, "the CIE 13.3 test-colour samples");
    for (const auto& name : testColourSampleNames()) {
        bool found = false;
        for (auto& s : tcs)
            if (s.name == name) {
                d.tcs_.push_back(s);
                found = true;
                break;
            }
        if (!found) throw InputError(tcsFile, "SAMPLE_ID", "has no sample " + name + "; expected TCS01 ... TCS14");
    }
    return d;
}

Spectrum ColordData::illuminant(std::string_view name) const {
    const std::string u = upper(name);
    if (!isCieIlluminantName(u)) {
        std::string known;
        for (const auto& n : cieIlluminantNames()) known += (known.empty() ? "" : ", ") + n;
        throw InputError("", "illuminant",
                         "'" + std::string(name) + "' is not a known CIE illuminant; expected one of " + known);
    }
    auto sets = readTable(dir_, "illuminant/CIE-" + u + ".sp", SpectrumUse::Emission, 1, "CIE illuminant " + u);
    return sets[0].spectrum;
}

const Spectrum& ColordData::testColourSample(std::string_view name) const {
    std::string u = upper(name);
    if (u.size() == 4 && u.rfind("TCS", 0) == 0 && std::isdigit((unsigned char)u[3])) u = "TCS0" + u.substr(3);
    for (const auto& s : tcs_)
        if (s.name == u) return s.spectrum;
    throw InputError("", "test-colour sample",
                     "'" + std::string(name) + "' is not a CIE 13.3 test-colour sample; expected TCS01 ... TCS14");
}

}  // namespace lightlab
