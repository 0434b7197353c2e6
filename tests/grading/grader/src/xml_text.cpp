#include "lightlab_grading/xml_text.hpp"

#include <cmath>
#include <cstdio>

namespace lightlab::grading {

namespace {

constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD

void appendUtf8(std::string& out, char32_t c) {
    if (c < 0x80) {
        out += char(c);
    } else if (c < 0x800) {
        out += char(0xC0 | (c >> 6));
        out += char(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += char(0xE0 | (c >> 12));
        out += char(0x80 | ((c >> 6) & 0x3F));
        out += char(0x80 | (c & 0x3F));
    } else {
        out += char(0xF0 | (c >> 18));
        out += char(0x80 | ((c >> 12) & 0x3F));
        out += char(0x80 | ((c >> 6) & 0x3F));
        out += char(0x80 | (c & 0x3F));
    }
}

/// Decodes one code point at `i`. Returns the number of bytes of a well-formed sequence (and sets
/// `c`), or 0 with `skip` set to the length of the maximal ill-formed subpart (at least 1). The
/// ranges of the second byte are those of Unicode's table of well-formed UTF-8 byte sequences:
/// E0 A0..BF (no overlong), ED 80..9F (no surrogates), F0 90..BF, F4 80..8F (nothing above U+10FFFF).
std::size_t decode(const std::string& s, std::size_t i, char32_t& c, std::size_t& skip) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b0 = byte(i);
    skip = 1;
    if (b0 < 0x80) {
        c = b0;
        return 1;
    }
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF)
        length = 2;
    else if (b0 >= 0xE0 && b0 <= 0xEF) {
        length = 3;
        if (b0 == 0xE0) lo = 0xA0;
        if (b0 == 0xED) hi = 0x9F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        length = 4;
        if (b0 == 0xF0) lo = 0x90;
        if (b0 == 0xF4) hi = 0x8F;
    } else {
        return 0;  // a continuation byte, C0, C1 or F5..FF
    }
    char32_t value = b0 & (0xFF >> (length + 1));
    for (std::size_t k = 1; k < length; ++k) {
        if (i + k >= s.size()) return 0;
        const unsigned char b = byte(i + k);
        const bool ok = k == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xBF);
        if (!ok) return 0;
        value = (value << 6) | (b & 0x3F);
        skip = k + 1;
    }
    c = value;
    return length;
}

}  // namespace

std::string validUtf8(const std::string& bytes) {
    std::string out;
    out.reserve(bytes.size());
    for (std::size_t i = 0; i < bytes.size();) {
        char32_t c = 0;
        std::size_t skip = 1;
        const std::size_t length = decode(bytes, i, c, skip);
        if (length > 0) {
            out.append(bytes, i, length);
            i += length;
        } else {
            out += kReplacement;
            i += skip;
        }
    }
    return out;
}

bool isXmlChar(char32_t c) {
    return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
           (c >= 0x10000 && c <= 0x10FFFF);
}

std::string xmlText(const std::string& bytes) {
    const std::string text = validUtf8(bytes);
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        char32_t c = 0;
        std::size_t skip = 1;
        const std::size_t length = decode(text, i, c, skip);  // well-formed by now: length > 0
        i += length > 0 ? length : skip;
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                if (length == 0 || !isXmlChar(c))
                    out += kReplacement;
                else
                    appendUtf8(out, c);
        }
    }
    return out;
}

std::string decimalSeconds(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6f", seconds);
    return buffer;
}

}  // namespace lightlab::grading
