#pragma once
/// \file xml_text.hpp
/// Text that a submission may have printed, made safe for the reports: strict UTF-8 and the
/// characters XML 1.0 allows, whatever bytes came (docs/grading.md, "The reports").
#include <string>

namespace lightlab::grading {

/// The text with every byte sequence that is not well-formed UTF-8 replaced by U+FFFD: overlong
/// forms, UTF-16 surrogates (ED A0..BF ..), code points above U+10FFFF, lead bytes C0, C1 and F5..FF,
/// stray continuation bytes and truncated sequences (each maximal ill-formed subpart becomes one
/// U+FFFD, as Unicode's "substitution of maximal subparts" recommends).
std::string validUtf8(const std::string& bytes);

/// Whether XML 1.0 allows the code point in a document: tab, LF, CR, U+0020..U+D7FF,
/// U+E000..U+FFFD and U+10000..U+10FFFF.
bool isXmlChar(char32_t c);

/// validUtf8, then every code point XML does not allow (control characters other than tab, LF and
/// CR, U+FFFE, U+FFFF) replaced by U+FFFD, and & < > " ' escaped: text for an attribute or element.
std::string xmlText(const std::string& bytes);

/// Seconds as a plain decimal number ("0.000025", never "2.5e-05"), as XML Schema's xs:decimal wants.
std::string decimalSeconds(double seconds);

}  // namespace lightlab::grading
