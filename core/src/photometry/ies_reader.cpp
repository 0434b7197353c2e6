// IES LM-63 reader (docs/photometry.md). The file is: an optional version line, header lines
// (keywords `[KEY] value`, or free text in 1986 files), a `TILT=` line, then a stream of numbers
// separated by spaces, commas or line breaks:
//   [tilt data if TILT=INCLUDE]
//   lamps  lumens/lamp  multiplier  #vertical  #horizontal  type  units  width  length  height
//   ballast-factor  third-factor  input-watts
//   vertical angles, horizontal angles, then one row of candela values per horizontal angle.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lightlab/errors.hpp"
#include "lightlab/photometry/ies_file.hpp"

namespace lightlab {

std::string_view toString(IesEdition e) {
    switch (e) {
        case IesEdition::LM63_1986: return "LM-63-1986";
        case IesEdition::LM63_1991: return "LM-63-1991";
        case IesEdition::LM63_1995: return "LM-63-1995";
        case IesEdition::LM63_2002: return "LM-63-2002";
        case IesEdition::LM63_2019: return "LM-63-2019";
    }
    return "LM-63";
}

double IesTilt::factorAt(double tiltDeg) const {
    if (kind == Kind::None || anglesDeg.empty()) return 1.0;
    if (tiltDeg <= anglesDeg.front()) return factors.front();
    if (tiltDeg >= anglesDeg.back()) return factors.back();
    auto hi = std::size_t(std::upper_bound(anglesDeg.begin(), anglesDeg.end(), tiltDeg) - anglesDeg.begin());
    const std::size_t lo = hi - 1;
    const double f = (tiltDeg - anglesDeg[lo]) / (anglesDeg[hi] - anglesDeg[lo]);
    return (1 - f) * factors[lo] + f * factors[hi];
}

double IesFile::declaredLampLumens() const { return lumensPerLamp > 0 ? lampCount * lumensPerLamp : 0.0; }

double IesFile::candelaScale() const {
    // The third factor is the ballast-lamp photometric factor only up to LM-63-1995; LM-63-2002 calls it
    // "future use" (always 1) and LM-63-2019 the "file generation type" (1.00000, 1.00001, ...).
    const bool thirdIsPhotometric =
        edition == IesEdition::LM63_1986 || edition == IesEdition::LM63_1991 || edition == IesEdition::LM63_1995;
    return candelaMultiplier * ballastFactor * (thirdIsPhotometric ? thirdFactor : 1.0);
}

std::optional<std::string> IesFile::keyword(std::string_view key) const {
    for (const auto& k : keywords)
        if (k.key == key) return k.value;
    return std::nullopt;
}

std::string IesFile::luminousOpening() const {
    const double m = metresPerUnit();
    const double w = width * m, l = length * m, h = height * m;
    char buf[160];
    auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); };
    if (w == 0 && l == 0 && h == 0) return "a point (no luminous opening given)";
    if (w > 0 && l > 0 && h == 0)
        std::snprintf(buf, sizeof buf, "a %.3g m x %.3g m rectangle", w, l);
    else if (w > 0 && l > 0 && h > 0)
        std::snprintf(buf, sizeof buf, "a %.3g m x %.3g m x %.3g m box (luminous sides)", w, l, h);
    else if (w < 0 && l == 0 && h == 0)
        std::snprintf(buf, sizeof buf, "a circle of %.3g m diameter (1995 encoding)", -w);
    else if (w < 0 && l < 0 && same(w, l) && h == 0)
        std::snprintf(buf, sizeof buf, "a circle of %.3g m diameter", -w);
    else if (w < 0 && l < 0 && h < 0 && same(w, l) && same(w, h))
        std::snprintf(buf, sizeof buf, "a sphere of %.3g m diameter", -w);
    else if (w < 0 && l < 0 && same(w, l) && h > 0)
        std::snprintf(buf, sizeof buf, "a vertical cylinder, %.3g m diameter, %.3g m tall", -w, h);
    else if (w < 0 && l < 0 && h == 0)
        std::snprintf(buf, sizeof buf, "an ellipse of %.3g m x %.3g m", -w, -l);
    else
        std::snprintf(buf, sizeof buf, "width %.3g m, length %.3g m, height %.3g m (shape code not recognised)", w, l,
                      h);
    return buf;
}

namespace {

struct Line {
    int number = 0;
    std::string text;  ///< without the line break (CR of CRLF removed)
};

/// Lines of the file. A Ctrl-Z byte (0x1A, the DOS end-of-file mark) ends the file.
std::vector<Line> splitLines(std::string_view bytes) {
    if (auto z = bytes.find('\x1A'); z != std::string_view::npos) bytes = bytes.substr(0, z);
    if (bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);  // UTF-8 byte order mark
    std::vector<Line> lines;
    std::size_t start = 0;
    int number = 1;
    while (start <= bytes.size()) {
        std::size_t end = bytes.find('\n', start);
        if (end == std::string_view::npos) end = bytes.size();
        std::string text(bytes.substr(start, end - start));
        if (!text.empty() && text.back() == '\r') text.pop_back();
        if (!(end == bytes.size() && text.empty())) lines.push_back({number, std::move(text)});
        start = end + 1;
        ++number;
    }
    return lines;
}

bool isValidUtf8(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const unsigned char c = (unsigned char)s[i];
        std::size_t extra = 0;
        if (c < 0x80)
            extra = 0;
        else if ((c >> 5) == 0x6)
            extra = 1;
        else if ((c >> 4) == 0xE)
            extra = 2;
        else if ((c >> 3) == 0x1E)
            extra = 3;
        else
            return false;
        if (i + extra >= s.size() && extra > 0) return false;
        for (std::size_t k = 1; k <= extra; ++k)
            if (((unsigned char)s[i + k] >> 6) != 0x2) return false;
        i += extra + 1;
    }
    return true;
}

/// Header text as UTF-8: files are ASCII by the standard, Latin-1 in practice (° is byte 0xB0).
std::string toUtf8(std::string_view s) {
    if (isValidUtf8(s)) return std::string(s);
    std::string out;
    for (unsigned char c : s) {
        if (c < 0x80) {
            out += char(c);
        } else {
            out += char(0xC0 | (c >> 6));
            out += char(0x80 | (c & 0x3F));
        }
    }
    return out;
}

std::string trim(std::string_view s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace((unsigned char)s[a])) ++a;
    while (b > a && std::isspace((unsigned char)s[b - 1])) --b;
    return std::string(s.substr(a, b - a));
}

std::string upper(std::string s) {
    for (char& c : s) c = char(std::toupper((unsigned char)c));
    return s;
}

std::string lineField(int line) { return "line " + std::to_string(line); }

/// Control characters (a NUL among them) written as \xNN: a message must show them, and a NUL would
/// end the message's C string (what()) early (found by fuzz_ies).
std::string printable(std::string_view s) {
    std::string out;
    for (unsigned char c : s) {
        if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", unsigned(c));
            out += buf;
        } else {
            out += char(c);
        }
    }
    return out;
}

std::string shortText(std::string_view token) {
    std::string t = printable(toUtf8(token.substr(0, 40)));
    return "'" + t + (token.size() > 40 ? "...'" : "'");
}

std::string number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

/// The numbers after the TILT line, each with the line it stands on.
class NumberStream {
public:
    NumberStream(const std::vector<Line>& lines, std::size_t firstLine, std::string file) : file_(std::move(file)) {
        for (std::size_t i = firstLine; i < lines.size(); ++i) {
            const std::string& text = lines[i].text;
            std::size_t p = 0;
            while (p < text.size()) {
                while (p < text.size() && (std::isspace((unsigned char)text[p]) || text[p] == ',')) ++p;
                std::size_t q = p;
                while (q < text.size() && !std::isspace((unsigned char)text[q]) && text[q] != ',') ++q;
                if (q > p) tokens_.push_back({text.substr(p, q - p), lines[i].number});
                p = q;
            }
        }
        lastLine_ = lines.empty() ? 1 : lines.back().number;
    }

    bool atEnd() const { return next_ >= tokens_.size(); }
    int line() const { return atEnd() ? lastLine_ : tokens_[next_].line; }
    const std::string& peek() const { return tokens_[next_].text; }
    void skip() { ++next_; }
    std::size_t remaining() const { return tokens_.size() - next_; }

    /// The next number; `what` says what it is for the message ("the number of lamps").
    double number(const std::string& what) {
        if (atEnd())
            throw InputError(file_, lineField(lastLine_),
                             "the file ends before " + what + " (the numbers after TILT= are incomplete)");
        const Token& t = tokens_[next_];
        std::string_view s = t.text;
        if (!s.empty() && s.front() == '+') s.remove_prefix(1);
        double v = 0;
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
            throw InputError(file_, lineField(t.line), shortText(t.text) + " is not a number; expected " + what);
        ++next_;
        return v;
    }

    /// An integer (1986 files may write it as "1.0"), within [lo, hi].
    int integer(const std::string& what, int lo, int hi) {
        const int at = line();
        const double v = number(what);
        if (v != std::floor(v))
            throw InputError(file_, lineField(at), number_(v) + " is not a whole number; expected " + what);
        if (v < lo || v > hi)
            throw InputError(file_, lineField(at),
                             number_(v) + " is out of range for " + what + ", expected " + std::to_string(lo) + " to " +
                                 std::to_string(hi));
        return int(v);
    }

private:
    static std::string number_(double v) { return lightlab::number(v); }
    struct Token {
        std::string text;
        int line;
    };
    std::vector<Token> tokens_;
    std::size_t next_ = 0;
    int lastLine_ = 1;
    std::string file_;
};

/// The edition from the first line, or nullopt for a 1986 file (whose first line is free text).
std::optional<IesEdition> editionOf(const std::string& firstLine, std::vector<std::string>& warnings) {
    const std::string tag = upper(trim(firstLine));
    auto byYear = [&](int year) -> std::optional<IesEdition> {
        switch (year) {
            case 1986: return IesEdition::LM63_1986;
            case 1991: return IesEdition::LM63_1991;
            case 1995: return IesEdition::LM63_1995;
            case 2002: return IesEdition::LM63_2002;
            case 2019: return IesEdition::LM63_2019;
        }
        return std::nullopt;
    };
    for (const std::string prefix : {"IESNA:LM-63-", "IES:LM-63-"}) {
        if (tag.rfind(prefix, 0) == 0) {
            const std::string digits = tag.substr(prefix.size());
            const int year = std::atoi(digits.c_str());
            if (auto e = byYear(year)) return e;
            warnings.push_back("version line '" + trim(firstLine) + "' names no known edition; read as LM-63-2002");
            return IesEdition::LM63_2002;
        }
    }
    if (tag == "IESNA91") return IesEdition::LM63_1991;
    if (tag.rfind("IESNA", 0) == 0) {  // e.g. "IESNA95": not a tag of any edition, seen in the wild
        const std::string digits = tag.substr(5);
        const int yy = std::atoi(digits.c_str());
        std::optional<IesEdition> e = digits.empty() ? std::nullopt : byYear(yy < 50 ? 2000 + yy : 1900 + yy);
        if (!e) e = IesEdition::LM63_1995;
        warnings.push_back("version line '" + trim(firstLine) + "' is not the tag of any LM-63 edition; read as " +
                           std::string(toString(*e)));
        return e;
    }
    return std::nullopt;
}

bool isTiltLine(const std::string& text, std::string& value) {
    const std::string t = trim(text);
    if (t.size() < 5 || upper(t.substr(0, 4)) != "TILT") return false;
    std::size_t p = 4;
    while (p < t.size() && t[p] == ' ') ++p;
    if (p >= t.size() || t[p] != '=') return false;
    value = trim(t.substr(p + 1));
    return true;
}

void readTiltData(NumberStream& in, IesTilt& tilt, const std::string& file) {
    tilt.lampToLuminaireGeometry = in.integer("the lamp-to-luminaire geometry of the TILT data (1, 2 or 3)", 1, 3);
    const int count = in.integer("the number of tilt angles", 1, 10000);
    for (int i = 0; i < count; ++i) {
        const int at = in.line();
        const double a = in.number("tilt angle " + std::to_string(i + 1) + " of " + std::to_string(count));
        if (a < 0 || a > 180)
            throw InputError(file, lineField(at),
                             "tilt angle " + number(a) + " is out of range, expected 0 to 180 degrees");
        if (!tilt.anglesDeg.empty() && !(a > tilt.anglesDeg.back()))
            throw InputError(file, lineField(at),
                             "tilt angle " + number(a) + " does not increase (after " + number(tilt.anglesDeg.back()) +
                                 "), expected ascending tilt angles");
        tilt.anglesDeg.push_back(a);
    }
    for (int i = 0; i < count; ++i) {
        const int at = in.line();
        const double f = in.number("tilt multiplying factor " + std::to_string(i + 1) + " of " + std::to_string(count));
        if (f < 0)
            throw InputError(file, lineField(at),
                             "tilt multiplying factor " + number(f) + " is negative, expected a factor >= 0");
        tilt.factors.push_back(f);
    }
}

std::string readFileBytes(const std::string& path, const std::string& what) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such file (" + what + ")");
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, expected " + what);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot be opened for reading");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

void readHeader(const std::vector<Line>& lines, std::size_t& i, IesFile& f, std::string& tiltValue) {
    // Keywords each edition requires (LM-63-1995 section 5.2, LM-63-2002 section 5.3).
    static const std::set<std::string> standardKeywords = {
        "TEST",         "TESTLAB",    "TESTDATE",      "NEARFIELD",    "MANUFAC",          "LUMCAT",
        "LUMINAIRE",    "LAMPCAT",    "LAMP",          "BALLAST",      "BALLASTCAT",       "MAINTCAT",
        "DISTRIBUTION", "FLASHAREA",  "COLORCONSTANT", "LAMPPOSITION", "ISSUEDATE",        "OTHER",
        "SEARCH",       "MORE",       "BLOCK",         "ENDBLOCK",     "LUMINOUSGEOMETRY", "FILEGENINFO",
        "TESTMETHOD",   "PHOTOMETER", "PRODUCTINFO"};
    std::vector<std::string> unknown;
    std::size_t longLines = 0;
    int firstLongLine = 0;
    const std::size_t maxLength =
        (f.edition == IesEdition::LM63_2002 || f.edition == IesEdition::LM63_2019) ? 256 : 132;
    for (const Line& l : lines)
        if (l.text.size() > maxLength && longLines++ == 0) firstLongLine = l.number;
    if (longLines > 0)
        f.warnings.push_back(std::to_string(longLines) + " line(s) longer than the " + std::to_string(maxLength) +
                             " characters " + std::string(toString(f.edition)) + " allows (first: line " +
                             std::to_string(firstLongLine) + ")");

    for (; i < lines.size(); ++i) {
        const Line& l = lines[i];
        if (isTiltLine(l.text, tiltValue)) {
            if (!unknown.empty()) {
                std::string list;
                for (const auto& k : unknown) list += (list.empty() ? "[" : ", [") + k + "]";
                f.warnings.push_back("non-standard keyword(s) " + list + " (kept, not interpreted)");
            }
            return;
        }
        const std::string t = trim(l.text);
        if (t.empty()) continue;
        const std::size_t close = t.find(']');
        if (t.front() == '[' && close != std::string::npos) {
            const std::string key = upper(trim(t.substr(1, close - 1)));
            const std::string value = toUtf8(trim(t.substr(close + 1)));
            if (key == "MORE" && !f.keywords.empty()) {
                f.keywords.back().value += "\n" + value;
                continue;
            }
            if (!key.empty() && key[0] != '_' && !standardKeywords.count(key) &&
                std::find(unknown.begin(), unknown.end(), key) == unknown.end())
                unknown.push_back(key);
            f.keywords.push_back({key, value, l.number});
        } else {
            if (f.edition != IesEdition::LM63_1986 && f.freeText.empty())
                f.warnings.push_back("line " + std::to_string(l.number) +
                                     " of the header is not a [KEYWORD] line: " + shortText(t));
            f.freeText.push_back(toUtf8(t));
        }
    }
    throw InputError(f.path, lineField(lines.empty() ? 1 : lines.back().number),
                     "the file ends without a TILT= line; expected the header to end with TILT=NONE, TILT=INCLUDE "
                     "or TILT=<file> (is this an IES LM-63 file?)");
}

void warnAboutKeywords(IesFile& f) {
    std::vector<std::string> required;
    if (f.edition == IesEdition::LM63_1995) required = {"TEST", "MANUFAC"};
    if (f.edition == IesEdition::LM63_2002 || f.edition == IesEdition::LM63_2019)
        required = {"TEST", "TESTLAB", "ISSUEDATE", "MANUFAC"};
    std::string missing;
    for (const auto& k : required)
        if (!f.keyword(k)) missing += (missing.empty() ? "[" : ", [") + k + "]";
    if (!missing.empty())
        f.warnings.push_back("keyword(s) " + missing + " required by " + std::string(toString(f.edition)) +
                             " are missing");
}

/// LM-63's type C horizontal ranges: 0 (axial), 0–90 (quadrant), 0–180 and 90–270 (bilateral), 0–360.
void checkHorizontalRange(IesFile& f, int firstLine, int lastLine) {
    const auto& h = f.horizontalDeg;
    auto is = [](double a, double b) { return std::abs(a - b) < 1e-6; };
    if (f.photometricType == 1) {
        if (h.size() == 1) {
            if (!is(h[0], 0))
                f.warnings.push_back("the single horizontal angle is " + number(h[0]) +
                                     "°, expected 0° (read as rotationally symmetric)");
            return;
        }
        const double first = h.front(), last = h.back();
        if (is(first, 0) && (is(last, 90) || is(last, 180) || is(last, 360))) return;
        if (is(first, 90) && is(last, 270)) return;
        const double step = h[h.size() - 1] - h[h.size() - 2];
        if (is(first, 0) && is(last + step, 360)) {
            f.warnings.push_back("the horizontal angles end at " + number(last) +
                                 "° without the 360° entry; it is taken equal to 0°");
            return;
        }
        throw InputError(f.path, lineField(is(first, 0) || is(first, 90) ? lastLine : firstLine),
                         "horizontal angles from " + number(first) + "° to " + number(last) +
                             "° are not a type C range; expected 0 (axially symmetric), 0-90 (quadrant symmetric), "
                             "0-180 or 90-270 (bilaterally symmetric) or 0-360 (no symmetry)");
    }
    // Types A and B: −90…90, or 0…90 for a luminaire laterally symmetric about its vertical plane.
    const double first = h.front(), last = h.back();
    if (h.size() >= 2 &&
        ((is(first, -90) && is(last, 90)) || (is(first, 0) && is(last, 90)) || (is(first, -180) && is(last, 180))))
        return;
    throw InputError(f.path, lineField(firstLine),
                     "horizontal angles from " + number(first) + "° to " + number(last) + "° are not a type " +
                         (f.photometricType == 2 ? "B" : "A") +
                         " range; expected -90 to 90, or 0 to 90 for a laterally symmetric luminaire");
}

void readAngles(NumberStream& in, IesFile& f, int count, const std::string& name, double lo, double hi,
                std::vector<double>& out, int& firstLine, int& lastLine) {
    firstLine = in.line();
    for (int i = 0; i < count; ++i) {
        const int at = in.line();
        const double a = in.number(name + " angle " + std::to_string(i + 1) + " of " + std::to_string(count));
        if (a < lo - 1e-9 || a > hi + 1e-9)
            throw InputError(f.path, lineField(at),
                             name + " angle " + number(a) + "° is out of range for photometric type " +
                                 std::string(f.photometricType == 1   ? "C"
                                             : f.photometricType == 2 ? "B"
                                                                      : "A") +
                                 ", expected " + number(lo) + "° to " + number(hi) + "°");
        if (!out.empty() && !(a > out.back()))
            throw InputError(f.path, lineField(at),
                             name + " angle " + number(a) + "° does not increase (it follows " + number(out.back()) +
                                 "°), expected strictly ascending angles");
        out.push_back(a);
        lastLine = at;
    }
}

}  // namespace

IesFile parseIes(std::string_view bytes, const std::string& fileName) {
    IesFile f;
    f.path = fileName;
    const std::vector<Line> lines = splitLines(bytes);
    if (lines.empty()) throw InputError(fileName, "", "is empty, expected an IES LM-63 file");

    std::size_t i = 0;
    if (auto edition = editionOf(lines[0].text, f.warnings)) {
        f.edition = *edition;
        f.versionLine = toUtf8(trim(lines[0].text));
        i = 1;
    }
    std::string tiltValue;
    readHeader(lines, i, f, tiltValue);
    warnAboutKeywords(f);
    const int tiltLine = lines[i].number;

    NumberStream in(lines, i + 1, fileName);
    const std::string tiltUpper = upper(tiltValue);
    if (tiltUpper == "NONE") {
        f.tilt.kind = IesTilt::Kind::None;
    } else if (tiltUpper == "INCLUDE") {
        f.tilt.kind = IesTilt::Kind::Include;
        readTiltData(in, f.tilt, fileName);
    } else if (tiltValue.empty()) {
        throw InputError(fileName, lineField(tiltLine),
                         "TILT= has no value, expected TILT=NONE, TILT=INCLUDE or TILT=<file>");
    } else if (printable(tiltValue) != tiltValue) {
        throw InputError(
            fileName, lineField(tiltLine),
            "TILT=" + printable(toUtf8(tiltValue)) +
                " names a file with a control character in its name, expected TILT=NONE, TILT=INCLUDE or TILT=<file>");
    } else {
        f.tilt.kind = IesTilt::Kind::File;
        const std::filesystem::path tiltPath = std::filesystem::path(fileName).parent_path() / tiltValue;
        f.tilt.fileName = tiltPath.string();
        const std::string tiltBytes = readFileBytes(
            f.tilt.fileName, "the TILT file named on line " + std::to_string(tiltLine) + " of " + fileName);
        const std::vector<Line> tiltLines = splitLines(tiltBytes);
        NumberStream tiltIn(tiltLines, 0, f.tilt.fileName);
        readTiltData(tiltIn, f.tilt, f.tilt.fileName);
    }

    // The thirteen numbers of lines 10 and 11 of LM-63-2002 (section 5.6).
    f.lampCount = in.integer("the number of lamps (the first value after TILT=" + tiltValue + ")", 1, 1000000);
    {
        const int at = in.line();
        f.lumensPerLamp = in.number("the lumens per lamp");
        if (f.lumensPerLamp < 0 && f.lumensPerLamp != -1)
            throw InputError(fileName, lineField(at),
                             "lumens per lamp " + number(f.lumensPerLamp) +
                                 " is negative, expected lumens > 0, or -1 for absolute photometry");
        if (f.lumensPerLamp == 0) f.warnings.push_back("the lumens per lamp are 0 (no lamp rating given)");
    }
    {
        const int at = in.line();
        f.candelaMultiplier = in.number("the candela multiplier");
        if (!(f.candelaMultiplier > 0))
            throw InputError(
                fileName, lineField(at),
                "candela multiplier " + number(f.candelaMultiplier) + " is not positive, expected a factor > 0");
    }
    const int nVertical = in.integer("the number of vertical angles", 2, 100000);
    const int nHorizontal = in.integer("the number of horizontal angles", 1, 100000);
    if (double(nVertical) * nHorizontal > 2e7)
        throw InputError(fileName, lineField(in.line()),
                         std::to_string(nVertical) + " x " + std::to_string(nHorizontal) +
                             " candela values are too many (more than 2e7)");
    f.photometricType = in.integer("the photometric type (1 = C, 2 = B, 3 = A)", 1, 3);
    f.unitsType = in.integer("the units type (1 = feet, 2 = metres)", 1, 2);
    f.width = in.number("the width of the luminous opening");
    f.length = in.number("the length of the luminous opening");
    f.height = in.number("the height of the luminous opening");
    {
        const int at = in.line();
        f.ballastFactor = in.number("the ballast factor");
        if (!(f.ballastFactor > 0))
            throw InputError(fileName, lineField(at),
                             "ballast factor " + number(f.ballastFactor) + " is not positive, expected a factor > 0");
    }
    {
        const int at = in.line();
        const bool photometric = f.edition == IesEdition::LM63_1986 || f.edition == IesEdition::LM63_1991 ||
                                 f.edition == IesEdition::LM63_1995;
        f.thirdFactor = in.number(photometric                          ? "the ballast-lamp photometric factor"
                                  : f.edition == IesEdition::LM63_2002 ? "the 'future use' value (1)"
                                                                       : "the file generation type");
        if (photometric && !(f.thirdFactor > 0))
            throw InputError(
                fileName, lineField(at),
                "ballast-lamp photometric factor " + number(f.thirdFactor) + " is not positive, expected a factor > 0");
    }
    {
        const int at = in.line();
        f.inputWatts = in.number("the input watts");
        if (f.inputWatts < 0)
            throw InputError(fileName, lineField(at),
                             "input watts " + number(f.inputWatts) + " is negative, expected watts >= 0");
    }

    const bool typeC = f.photometricType == 1;
    int vFirst = 0, vLast = 0, hFirst = 0, hLast = 0;
    readAngles(in, f, nVertical, "vertical", typeC ? 0 : -90, typeC ? 180 : 90, f.verticalDeg, vFirst, vLast);
    readAngles(in, f, nHorizontal, "horizontal", typeC ? 0 : -180, typeC ? 360 : 180, f.horizontalDeg, hFirst, hLast);
    checkHorizontalRange(f, hFirst, hLast);

    // Reserve no more than the numbers that are there: a short file must not allocate what it claims.
    f.candela.reserve(std::min(std::size_t(nVertical) * std::size_t(nHorizontal), in.remaining()));
    for (int h = 0; h < nHorizontal; ++h) {
        for (int v = 0; v < nVertical; ++v) {
            const int at = in.line();
            const double c = in.number("candela value " + std::to_string(v + 1) + " of " + std::to_string(nVertical) +
                                       " for horizontal angle " + number(f.horizontalDeg[std::size_t(h)]) + "° (row " +
                                       std::to_string(h + 1) + " of " + std::to_string(nHorizontal) + ")");
            if (c < 0)
                throw InputError(fileName, lineField(at),
                                 "candela value " + number(c) + " (horizontal " +
                                     number(f.horizontalDeg[std::size_t(h)]) + "°, vertical " +
                                     number(f.verticalDeg[std::size_t(v)]) + "°) is negative, expected >= 0");
            f.candela.push_back(c);
        }
    }
    // What may follow: nothing, or an END line (some writers add one; anything after it is ignored).
    if (!in.atEnd()) {
        if (upper(in.peek()) != "END")
            throw InputError(fileName, lineField(in.line()),
                             "unexpected " + shortText(in.peek()) + " after the last candela value (" +
                                 std::to_string(in.remaining()) +
                                 " more value(s)); expected the end of the file or END");
    }
    return f;
}

IesFile loadIes(const std::string& path) { return parseIes(readFileBytes(path, "an IES file (.ies)"), path); }

}  // namespace lightlab
