#pragma once
/// \file i18n.hpp
/// English and German for every label, explanation and message of the lab (the lecture is German).
/// Texts are looked up by key ("menu.presets"); patterns carry numbered placeholders {0}, {1}, ...
/// filled by format(). The table lives in i18n_strings.cpp; tests/lab checks that every key has both
/// languages with the same placeholders, and the state dump lists keys that were asked for but missing.
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::lab {

enum class Lang { En, De };
std::string_view langCode(Lang);                  ///< "en", "de"
std::optional<Lang> parseLang(std::string_view);  ///< "en" / "de" (also "english", "deutsch")

struct TranslationEntry {
    const char* key;
    const char* en;
    const char* de;
};
/// Every entry of the table (for the completeness test).
const std::vector<TranslationEntry>& translationTable();

/// Looks keys up in the current language. Unknown keys come back as the key itself (visible on
/// screen, never a crash) and are remembered in missing() for the state dump and the tests.
class Translator {
public:
    explicit Translator(Lang lang = Lang::En) : lang_(lang) {}
    Lang lang() const { return lang_; }
    void setLang(Lang lang) { lang_ = lang; }
    const char* operator()(std::string_view key) const;
    /// The text in a given language (used for the dump's en/de pairs).
    const char* in(Lang lang, std::string_view key) const;
    const std::set<std::string>& missing() const { return missing_; }

private:
    Lang lang_;
    mutable std::set<std::string> missing_;
};

/// Replace {0}, {1}, ... in pattern by args[0], args[1], ...
std::string format(std::string_view pattern, std::initializer_list<std::string> args);
std::string format(std::string_view pattern, const std::vector<std::string>& args);

// How every view writes numbers (docs/lab.md#numbers-on-screen), the same in the formula, the steps,
// the value and pin tables, the cross-section and the Light tab:
//   values (dot products, factors, colours, coordinates)  3 decimals               num, vec3Text
//   angles in degrees                                     1 decimal                degreesText, numDegrees
//   a model's parameters (p, q, n, exponents, k_c, ...)   as in the scene file     numShort
/// A value: 3 decimals; a lone value too small (< 0.001) or too large (≥ 10⁴) for that in 3
/// significant digits, so that a difference of 3.6e-06 does not read as 0.
std::string num(double v);
/// A parameter without trailing zeros: 16, 0.2, 1.5 (exponents, attenuation coefficients).
std::string numShort(double v);
/// An angle in degrees with one decimal, without the degree sign (the sentence around it has one).
std::string numDegrees(double deg);
/// An angle in degrees with one decimal and its sign: "12.5°".
std::string degreesText(double deg);
/// "(0.123, 0.456, 0.789)": every component with 3 decimals, so the parts of one vector or colour
/// read alike ("(-0.001, 0.483, 0.876)", not "(-0.000755, 0.483, 0.876)"); an exact 0 as "0".
std::string vec3Text(double x, double y, double z);
/// The placeholders a pattern uses, sorted ("{0}", "{1}").
std::vector<std::string> placeholdersOf(std::string_view pattern);

}  // namespace lightlab::lab
