#include "app/i18n/i18n.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace lightlab::lab {

std::string_view langCode(Lang lang) { return lang == Lang::De ? "de" : "en"; }

std::optional<Lang> parseLang(std::string_view s) {
    if (s == "en" || s == "english") return Lang::En;
    if (s == "de" || s == "deutsch" || s == "german") return Lang::De;
    return std::nullopt;
}

namespace {
const std::unordered_map<std::string_view, const TranslationEntry*>& index() {
    static const auto map = [] {
        std::unordered_map<std::string_view, const TranslationEntry*> m;
        for (const auto& e : translationTable()) m.emplace(e.key, &e);
        return m;
    }();
    return map;
}
}  // namespace

const char* Translator::in(Lang lang, std::string_view key) const {
    const auto& map = index();
    auto it = map.find(key);
    if (it == map.end()) {
        auto [pos, inserted] = missing_.insert(std::string(key));
        return pos->c_str();
    }
    return lang == Lang::De ? it->second->de : it->second->en;
}

const char* Translator::operator()(std::string_view key) const { return in(lang_, key); }

std::string format(std::string_view pattern, const std::vector<std::string>& args) {
    std::string out;
    out.reserve(pattern.size() + 16 * args.size());
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] == '{' && i + 2 < pattern.size() && pattern[i + 2] == '}' && pattern[i + 1] >= '0' &&
            pattern[i + 1] <= '9') {
            const std::size_t k = std::size_t(pattern[i + 1] - '0');
            if (k < args.size()) out += args[k];
            i += 2;
        } else {
            out += pattern[i];
        }
    }
    return out;
}

std::string format(std::string_view pattern, std::initializer_list<std::string> args) {
    return format(pattern, std::vector<std::string>(args));
}

std::string num(double v) {
    char buf[64];
    if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
    if (std::isnan(v)) return "NaN";
    const double a = std::abs(v);
    if (v == 0) return "0";
    if (a >= 1e4 || a < 1e-3)
        std::snprintf(buf, sizeof buf, "%.3g", v);
    else
        std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

std::string numShort(double v) {
    if (!std::isfinite(v)) return num(v);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

std::string numDegrees(double deg) {
    if (!std::isfinite(deg)) return num(deg);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f", deg);
    return std::string(buf) == "-0.0" ? "0.0" : buf;
}

std::string degreesText(double deg) { return numDegrees(deg) + "°"; }

namespace {
/// One component of a vector or colour: 3 decimals ("-0.000" written as "0.000"); an exact 0 as "0",
/// as num writes it (a term that max(0, ·) or a cutoff switched off).
std::string component(double v) {
    if (!std::isfinite(v) || v == 0 || std::abs(v) >= 1e4) return num(v);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return std::string(buf) == "-0.000" ? "0.000" : buf;
}
}  // namespace

std::string vec3Text(double x, double y, double z) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a known false positive) on "(" + std::string.
    std::string s = "(";
    s += component(x);
    s += ", ";
    s += component(y);
    s += ", ";
    s += component(z);
    s += ")";
    return s;
}

std::vector<std::string> placeholdersOf(std::string_view pattern) {
    std::vector<std::string> found;
    for (std::size_t i = 0; i + 2 < pattern.size(); ++i)
        if (pattern[i] == '{' && pattern[i + 2] == '}' && pattern[i + 1] >= '0' && pattern[i + 1] <= '9')
            found.emplace_back(pattern.substr(i, 3));
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
}

}  // namespace lightlab::lab
