// CGATS.17 reader (cgats_file.hpp, docs/spectral.md#data).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lightlab/errors.hpp"
#include "lightlab/spectral/cgats_file.hpp"

namespace lightlab {

const CgatsKeyword* CgatsFile::keyword(std::string_view name) const {
    for (const auto& k : keywords)
        if (k.name == name) return &k;
    return nullptr;
}

namespace {

struct Token {
    std::string text;
    int line = 0;
    bool quoted = false;
};

std::string lineField(int line) { return "line " + std::to_string(line); }

/// Control characters as \xNN (a NUL would end what() early), long text cut at 40 characters.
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

/// The tokens of one line: words separated by blanks, "quoted strings", nothing after a `#`.
std::vector<Token> tokensOf(std::string_view text, int line, const std::string& file) {
    std::vector<Token> out;
    std::size_t p = 0;
    while (p < text.size()) {
        const char c = text[p];
        if (c == ' ' || c == '\t' || c == '\v' || c == '\f') {
            ++p;
        } else if (c == '#') {
            break;
        } else if (c == '"') {
            const std::size_t close = text.find('"', p + 1);
            if (close == std::string_view::npos)
                throw InputError(file, lineField(line),
                                 "the quoted string " + shown(text.substr(p)) + " has no closing quote (\")");
            out.push_back({std::string(text.substr(p + 1, close - p - 1)), line, true});
            p = close + 1;
        } else {
            std::size_t q = p;
            while (q < text.size() && text[q] != ' ' && text[q] != '\t' && text[q] != '\v' && text[q] != '\f' &&
                   text[q] != '"' && text[q] != '#')
                ++q;
            out.push_back({std::string(text.substr(p, q - p)), line, false});
            p = q;
        }
    }
    return out;
}

/// All tokens of the file in order. CR of CRLF, a UTF-8 byte order mark and a Ctrl-Z end are dropped.
std::vector<Token> tokenize(std::string_view bytes, const std::string& file) {
    if (auto z = bytes.find('\x1A'); z != std::string_view::npos) bytes = bytes.substr(0, z);
    if (bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);
    std::vector<Token> tokens;
    std::size_t start = 0;
    int line = 1;
    while (start < bytes.size()) {
        std::size_t end = bytes.find('\n', start);
        if (end == std::string_view::npos) end = bytes.size();
        std::string_view text = bytes.substr(start, end - start);
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
        auto lineTokens = tokensOf(text, line, file);
        tokens.insert(tokens.end(), std::make_move_iterator(lineTokens.begin()),
                      std::make_move_iterator(lineTokens.end()));
        start = end + 1;
        ++line;
    }
    return tokens;
}

bool isKeywordName(const std::string& s) {
    if (s.empty() || !(std::isupper((unsigned char)s[0]) || s[0] == '_')) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return std::isupper((unsigned char)c) || std::isdigit((unsigned char)c) || c == '_';
    });
}

/// A file identifier: printable, no quotes, not one of the block words (SPECT, CMF, CTI3, IT8.7/2 ...).
bool isIdentifier(const std::string& s) {
    if (s.empty() || s.rfind("BEGIN_", 0) == 0 || s.rfind("END_", 0) == 0) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isgraph((unsigned char)c) != 0; });
}

/// A count keyword's value: a whole number in [1, limit].
long countOf(const CgatsKeyword& k, long limit, const std::string& file) {
    long v = 0;
    const char* b = k.value.data();
    auto [end, ec] = std::from_chars(b, b + k.value.size(), v);
    if (ec != std::errc() || end != b + k.value.size() || v < 1 || v > limit)
        throw InputError(file, lineField(k.line) + ", " + k.name,
                         shown(k.value) + " is not a whole number from 1 to " + std::to_string(limit));
    return v;
}

}  // namespace

CgatsFile parseCgats(std::string_view bytes, const std::string& fileName) {
    CgatsFile f;
    f.path = fileName;
    const std::vector<Token> tokens = tokenize(bytes, fileName);
    if (tokens.empty())
        throw InputError(fileName, "", "is empty, expected a CGATS file (such as colord's .sp and .cmf files)");

    std::size_t i = 0;
    // The identifier: the first word, alone on its line (SPECT, CMF, CTI1, ...).
    {
        const Token& t = tokens[0];
        const bool alone = tokens.size() == 1 || tokens[1].line != t.line;
        if (t.quoted || !alone || !isIdentifier(t.text))
            throw InputError(fileName, lineField(t.line),
                             shown(t.text) +
                                 " is not a CGATS file identifier; expected a first line with one word "
                                 "such as SPECT or CMF (is this a CGATS file?)");
        f.identifier = t.text;
        i = 1;
    }

    // Keywords until BEGIN_DATA_FORMAT.
    const long kMaxFields = 100000;
    while (i < tokens.size() && tokens[i].text != "BEGIN_DATA_FORMAT") {
        const Token& t = tokens[i];
        if (t.quoted || !isKeywordName(t.text))
            throw InputError(fileName, lineField(t.line),
                             shown(t.text) +
                                 " is not a keyword; expected KEYWORD value lines, "
                                 "then BEGIN_DATA_FORMAT");
        if (t.text == "BEGIN_DATA" || t.text == "END_DATA_FORMAT" || t.text == "END_DATA")
            throw InputError(fileName, lineField(t.line),
                             t.text +
                                 " comes before BEGIN_DATA_FORMAT; expected the field "
                                 "list (BEGIN_DATA_FORMAT ... END_DATA_FORMAT) first");
        CgatsKeyword k{t.text, "", t.line};
        ++i;
        // The value: the rest of the keyword's line (one word or quoted string by the standard).
        std::string value;
        while (i < tokens.size() && tokens[i].line == t.line) {
            if (!value.empty()) value += ' ';
            value += tokens[i].text;
            ++i;
        }
        k.value = value;
        f.keywords.push_back(std::move(k));
    }
    if (i >= tokens.size())
        throw InputError(fileName, lineField(tokens.back().line),
                         "the file ends without BEGIN_DATA_FORMAT; expected the "
                         "list of fields between BEGIN_DATA_FORMAT and END_DATA_FORMAT");
    f.formatLine = tokens[i].line;
    ++i;
    std::set<std::string> seen;
    while (i < tokens.size() && tokens[i].text != "END_DATA_FORMAT") {
        const Token& t = tokens[i];
        if (t.text == "BEGIN_DATA" || t.text == "END_DATA" || t.text == "BEGIN_DATA_FORMAT")
            throw InputError(fileName, lineField(t.line),
                             t.text + " inside the field list; expected END_DATA_FORMAT first");
        if (!seen.insert(t.text).second)
            throw InputError(fileName, lineField(t.line), "field " + shown(t.text) + " is listed twice");
        if (long(f.fields.size()) >= kMaxFields)
            throw InputError(fileName, lineField(t.line), "more than " + std::to_string(kMaxFields) + " fields");
        f.fields.push_back(t.text);
        ++i;
    }
    if (i >= tokens.size())
        throw InputError(fileName, lineField(tokens.back().line),
                         "the file ends without END_DATA_FORMAT (the field list "
                         "begun on line " +
                             std::to_string(f.formatLine) + " is not closed)");
    const int formatEnd = tokens[i].line;
    ++i;
    if (f.fields.empty())
        throw InputError(fileName, lineField(formatEnd),
                         "the field list is empty; expected field names such as SPEC_380");
    if (const CgatsKeyword* k = f.keyword("NUMBER_OF_FIELDS")) {
        const long n = countOf(*k, kMaxFields, fileName);
        if (n != long(f.fields.size()))
            throw InputError(fileName, lineField(k->line) + ", NUMBER_OF_FIELDS",
                             std::to_string(n) + " fields declared, but the field list (line " +
                                 std::to_string(f.formatLine) + ") has " + std::to_string(f.fields.size()));
    }

    // Keywords may also stand between the two blocks.
    while (i < tokens.size() && tokens[i].text != "BEGIN_DATA") {
        const Token& t = tokens[i];
        if (t.quoted || !isKeywordName(t.text) || t.text == "END_DATA")
            throw InputError(fileName, lineField(t.line),
                             "unexpected " + shown(t.text) + " after END_DATA_FORMAT; expected BEGIN_DATA");
        CgatsKeyword k{t.text, "", t.line};
        ++i;
        while (i < tokens.size() && tokens[i].line == t.line) {
            if (!k.value.empty()) k.value += ' ';
            k.value += tokens[i++].text;
        }
        f.keywords.push_back(std::move(k));
    }
    if (i >= tokens.size())
        throw InputError(fileName, lineField(tokens.back().line),
                         "the file ends without BEGIN_DATA; expected the values "
                         "between BEGIN_DATA and END_DATA");
    f.dataLine = tokens[i].line;
    ++i;
    const std::size_t n = f.fields.size();
    std::vector<CgatsCell> current;
    bool closed = false;
    for (; i < tokens.size(); ++i) {
        const Token& t = tokens[i];
        if (!t.quoted && t.text == "END_DATA") {
            closed = true;
            ++i;
            break;
        }
        if (!t.quoted && (t.text == "BEGIN_DATA" || t.text == "BEGIN_DATA_FORMAT" || t.text == "END_DATA_FORMAT"))
            throw InputError(fileName, lineField(t.line), t.text + " inside the data; expected END_DATA first");
        current.push_back({t.text, t.line});
        if (current.size() == n) {
            f.sets.push_back(std::move(current));
            current.clear();
        }
    }
    if (!closed)
        throw InputError(fileName, lineField(tokens.back().line),
                         "the file ends without END_DATA (the data begun on line " + std::to_string(f.dataLine) +
                             " are not closed)");
    const int endLine = tokens[i - 1].line;
    if (!current.empty())
        throw InputError(fileName, lineField(endLine),
                         "set " + std::to_string(f.sets.size() + 1) + " (from line " +
                             std::to_string(current.front().line) + ") has " + std::to_string(current.size()) + " of " +
                             std::to_string(n) + " values; expected one value per field");
    if (f.sets.empty())
        throw InputError(fileName, lineField(endLine), "the data block is empty; expected at least one set of values");
    if (const CgatsKeyword* k = f.keyword("NUMBER_OF_SETS")) {
        const long sets = countOf(*k, 1000000, fileName);
        if (sets != long(f.sets.size()))
            throw InputError(fileName, lineField(k->line) + ", NUMBER_OF_SETS",
                             std::to_string(sets) + " sets declared, but the data (line " + std::to_string(f.dataLine) +
                                 ") hold " + std::to_string(f.sets.size()));
    }
    if (i < tokens.size())
        throw InputError(fileName, lineField(tokens[i].line),
                         "unexpected " + shown(tokens[i].text) +
                             " after END_DATA; expected the end of the file (one table per file)");
    return f;
}

CgatsFile loadCgats(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path, "", "no such file (a CGATS spectral file such as .sp)");
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path, "", "is a folder, expected a CGATS spectral file (.sp)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot be opened for reading");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return parseCgats(bytes.str(), path);
}

}  // namespace lightlab
