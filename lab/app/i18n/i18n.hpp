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

/// A number for people: 3 decimals, or 3 significant digits when very small or large.
std::string num(double v);
/// A parameter without trailing zeros: 16, 0.2, 1.5 (exponents, attenuation coefficients).
std::string numShort(double v);
/// An angle for plots: one decimal.
std::string degreesText(double deg);
/// "(0.123, 0.456, 0.789)"
std::string vec3Text(double x, double y, double z);
/// The placeholders a pattern uses, sorted ("{0}", "{1}").
std::vector<std::string> placeholdersOf(std::string_view pattern);

}  // namespace lightlab::lab
