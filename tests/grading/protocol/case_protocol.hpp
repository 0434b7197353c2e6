#pragma once
/// \file case_protocol.hpp
/// The two text files between the grader and one exercise program (docs/grading.md, "How a check
/// runs"). Header-only and free of core: the exercise program links no part of core.
///
/// Inputs, written by the grader:           Report, written by the exercise program:
///   lightlab-grading-inputs 1                lightlab-grading-report 1 ex04
///   exercise ex04                            b 0                  (about to call case 0)
///   nonce 3f9c...                            o 0 3 0.25 0.5 1     (case 0's outputs)
///   cases 2                                  b 1
///   c 0 17 v0 v1 ... v16                     x 1 not_implemented ex04 is not implemented yet...
///   c 1 17 ...                               end 3f9c... 2        (complete: nonce and count)
/// Numbers are written with %.17g (inputs) and %.9g (float outputs): both round-trip exactly.
/// Points are given only for a report that ends with the nonce of this run and holds every case.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::grading::protocol {

inline constexpr std::string_view kInputsMagic = "lightlab-grading-inputs";
inline constexpr std::string_view kReportMagic = "lightlab-grading-report";
inline constexpr int kVersion = 1;

/// What an exception thrown by the student's function was.
inline constexpr std::string_view kNotImplemented = "not_implemented";
inline constexpr std::string_view kException = "exception";
inline constexpr std::string_view kUnknownException = "unknown_exception";

inline std::string formatNumber(double v, int digits = 17) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return buffer;
}

/// Parse one number ("nan", "inf" included); false when the text is not a whole number.
inline bool parseNumber(const std::string& text, double& value) {
    if (text.empty()) return false;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size();
}

/// Split a line at single spaces (the files never hold empty fields).
inline std::vector<std::string> splitFields(std::string_view line, std::size_t maxFields = 0) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (start <= line.size()) {
        if (maxFields && fields.size() + 1 == maxFields) {
            fields.emplace_back(line.substr(start));
            break;
        }
        const std::size_t space = line.find(' ', start);
        if (space == std::string_view::npos) {
            fields.emplace_back(line.substr(start));
            break;
        }
        fields.emplace_back(line.substr(start, space - start));
        start = space + 1;
    }
    return fields;
}

/// A message on one line: control characters become spaces, at most `limit` bytes.
inline std::string oneLine(std::string_view text, std::size_t limit = 400) {
    std::string out;
    for (char c : text) {
        if (out.size() >= limit) {
            out += "...";
            break;
        }
        out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
    }
    return out;
}

}  // namespace lightlab::grading::protocol
