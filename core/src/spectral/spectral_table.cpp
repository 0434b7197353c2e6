// Spectra from CGATS data sets (spectral_table.hpp, docs/spectral.md#data).
#include "lightlab/spectral/spectral_table.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>

#include "lightlab/errors.hpp"

namespace lightlab {

namespace {

std::string number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

/// Control characters as \xNN (a NUL would end what() early), long text cut at 40 characters.
std::string printable(std::string_view s) {
    std::string out;
    for (unsigned char c : s.substr(0, 40)) {
        if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", unsigned(c));
            out += buf;
        } else {
            out += char(c);
        }
    }
    return out + (s.size() > 40 ? "..." : "");
}

std::string shown(std::string_view s) {
    std::string out = "'";
    for (unsigned char c : s.substr(0, 40)) {
        if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", unsigned(c));
            out += buf;
        } else {
            out += char(c);
        }
    }
    return out + (s.size() > 40 ? "...'" : "'");
}

std::optional<double> parseNumber(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

const char* valueNoun(SpectrumUse use) {
    switch (use) {
        case SpectrumUse::Emission: return "spectral power";
        case SpectrumUse::Reflectance: return "reflectance";
        case SpectrumUse::ColourMatching: return "colour-matching value";
        case SpectrumUse::Basis: return "basis value";
    }
    return "value";
}

/// The rules every spectrum obeys (docs/spectral.md#bad-input). `fieldOf(i)` names sample i.
template <class FieldOf>
void checkSamples(const std::vector<double>& nm, const std::vector<double>& values, SpectrumUse use,
                  const std::string& file, FieldOf fieldOf, const std::string& whole) {
    if (nm.size() < 2)
        throw InputError(file, whole,
                         std::to_string(nm.size()) +
                             " sample(s); expected at least two wavelengths "
                             "(a spectrum is read between its samples)");
    for (std::size_t i = 0; i < nm.size(); ++i) {
        if (!std::isfinite(nm[i])) throw InputError(file, fieldOf(i), "wavelength " + number(nm[i]) + " is not finite");
        if (!std::isfinite(values[i]))
            throw InputError(file, fieldOf(i),
                             std::string(valueNoun(use)) + " " + number(values[i]) + " is not finite");
        if (i > 0 && !(nm[i] > nm[i - 1]))
            throw InputError(file, fieldOf(i),
                             "wavelength " + number(nm[i]) + " nm does not increase (it follows " + number(nm[i - 1]) +
                                 " nm); expected strictly increasing wavelengths");
        if (use != SpectrumUse::Basis && values[i] < 0)
            throw InputError(file, fieldOf(i),
                             std::string(valueNoun(use)) + " " + number(values[i]) + " at " + number(nm[i]) +
                                 " nm is negative; expected a value >= 0");
    }
    if (nm.front() > kVisibleFirstNm || nm.back() < kVisibleLastNm)
        throw InputError(file, whole,
                         "covers " + number(nm.front()) + " to " + number(nm.back()) +
                             " nm; expected data from 380 nm or below to 780 nm or above (the range "
                             "LightLab integrates over, docs/spectral.md#range)");
    if (use == SpectrumUse::Emission) {
        const Spectrum s(nm, values);
        bool any = false;
        for (int l = int(kVisibleFirstNm); l <= int(kVisibleLastNm) && !any; ++l) any = s.at(l) > 0;
        if (!any)
            throw InputError(file, whole,
                             "has no power between 380 and 780 nm (every value there is 0); expected a light");
    }
}

struct Band {
    std::vector<std::size_t> columns;  ///< the SPEC_ fields' columns
    std::vector<double> nm;
};

/// The wavelengths of the SPEC_<n> fields: n in nm, or in thousandths of a nm (colord's 1 nm CIE-A file
/// writes SPEC_300000 for 300 nm), checked against SPECTRAL_START_NM / _END_NM / _BANDS when given.
Band bandOf(const CgatsFile& f) {
    Band b;
    std::vector<long long> named;
    for (std::size_t c = 0; c < f.fields.size(); ++c) {
        const std::string& name = f.fields[c];
        if (name.rfind("SPEC_", 0) != 0) continue;
        const std::string digits = name.substr(5);
        long long n = 0;
        auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
        if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || n < 0)
            throw InputError(f.path, "line " + std::to_string(f.formatLine) + ", field " + printable(name),
                             "is not SPEC_<wavelength in nm>");
        b.columns.push_back(c);
        named.push_back(n);
    }
    const std::string formatField = "line " + std::to_string(f.formatLine);
    if (b.columns.empty())
        throw InputError(f.path, formatField,
                         "no SPEC_<nm> field; expected spectral fields such as SPEC_380 ... SPEC_780");

    const CgatsKeyword* start = f.keyword("SPECTRAL_START_NM");
    const CgatsKeyword* stop = f.keyword("SPECTRAL_END_NM");
    const CgatsKeyword* bands = f.keyword("SPECTRAL_BANDS");
    if (!start && !stop && !bands) {
        for (long long n : named) b.nm.push_back(double(n));
        return b;
    }
    auto need = [&](const CgatsKeyword* k, const char* name) -> double {
        if (!k)
            throw InputError(f.path, name,
                             "missing: the keywords SPECTRAL_START_NM, SPECTRAL_END_NM and SPECTRAL_BANDS "
                             "go together");
        const auto v = parseNumber(k->value);
        if (!v || !std::isfinite(*v))
            throw InputError(f.path, "line " + std::to_string(k->line) + ", " + name,
                             shown(k->value) + " is not a number");
        return *v;
    };
    const double first = need(start, "SPECTRAL_START_NM"), last = need(stop, "SPECTRAL_END_NM");
    const double count = need(bands, "SPECTRAL_BANDS");
    const std::string bandsField = "line " + std::to_string(bands->line) + ", SPECTRAL_BANDS";
    if (count != double(b.columns.size()))
        throw InputError(f.path, bandsField,
                         number(count) + " bands declared, but the field list has " + std::to_string(b.columns.size()) +
                             " SPEC_ fields");
    if (count < 2) throw InputError(f.path, bandsField, "1 band; expected at least two wavelengths");
    if (!(last > first))
        throw InputError(f.path, "line " + std::to_string(stop->line) + ", SPECTRAL_END_NM",
                         number(last) + " nm is not above SPECTRAL_START_NM " + number(first) + " nm");
    const double step = (last - first) / (count - 1);
    for (std::size_t i = 0; i < b.columns.size(); ++i) {
        const double nm = first + double(i) * step;
        const double n = double(named[i]);
        if (std::abs(n - nm) > 0.5 && std::abs(n / 1000.0 - nm) > 0.0005)
            throw InputError(f.path, formatField + ", field " + f.fields[b.columns[i]],
                             "names " + number(n) +
                                 " nm, but SPECTRAL_START_NM, SPECTRAL_END_NM and SPECTRAL_BANDS put " + number(nm) +
                                 " nm there");
        b.nm.push_back(nm);
    }
    return b;
}

}  // namespace

std::vector<NamedSpectrum> spectraFromCgats(const CgatsFile& f, SpectrumUse use) {
    const Band band = bandOf(f);
    std::optional<std::size_t> idColumn;
    for (std::size_t c = 0; c < f.fields.size(); ++c)
        if (f.fields[c] == "SAMPLE_ID" || f.fields[c] == "SAMPLE_NAME") idColumn = c;
    std::vector<NamedSpectrum> out;
    for (std::size_t s = 0; s < f.sets.size(); ++s) {
        const auto& set = f.sets[s];
        NamedSpectrum named;
        named.line = set.front().line;
        named.name = idColumn ? set[*idColumn].text : "set " + std::to_string(s + 1);
        std::vector<double> values;
        for (std::size_t i = 0; i < band.columns.size(); ++i) {
            const CgatsCell& cell = set[band.columns[i]];
            const auto v = parseNumber(cell.text);
            if (!v)
                throw InputError(f.path, "line " + std::to_string(cell.line) + ", " + f.fields[band.columns[i]],
                                 shown(cell.text) + " is not a number; expected the " + valueNoun(use) + " at " +
                                     number(band.nm[i]) + " nm");
            values.push_back(*v);
        }
        auto fieldOf = [&](std::size_t i) {
            return "line " + std::to_string(set[band.columns[i]].line) + ", " + f.fields[band.columns[i]];
        };
        const std::string whole = "line " + std::to_string(named.line) + ", " + printable(named.name);
        checkSamples(band.nm, values, use, f.path, fieldOf, whole);
        named.spectrum = Spectrum(band.nm, std::move(values));
        out.push_back(std::move(named));
    }
    return out;
}

Spectrum checkedSpectrum(std::vector<double> wavelengthsNm, std::vector<double> values, SpectrumUse use,
                         const std::string& file, const std::string& field) {
    if (wavelengthsNm.size() != values.size())
        throw InputError(file, field,
                         std::to_string(wavelengthsNm.size()) + " wavelengths but " + std::to_string(values.size()) +
                             " values; expected one value per wavelength");
    auto fieldOf = [&](std::size_t i) { return field + "[" + std::to_string(i) + "]"; };
    checkSamples(wavelengthsNm, values, use, file, fieldOf, field);
    return Spectrum(std::move(wavelengthsNm), std::move(values));
}

}  // namespace lightlab
