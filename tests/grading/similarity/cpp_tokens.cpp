// The tokenizer behind the similarity check (docs/grading.md#similarity). It only has to cut text
// the compiler accepted into the same tokens twice, not to diagnose anything.
#include "cpp_tokens.hpp"

#include <array>
#include <cstddef>
#include <set>
#include <string_view>

namespace lightlab::grading {
namespace {

const std::set<std::string_view>& keywords() {
    static const std::set<std::string_view> k = {"alignas",
                                                 "alignof",
                                                 "asm",
                                                 "auto",
                                                 "bool",
                                                 "break",
                                                 "case",
                                                 "catch",
                                                 "char",
                                                 "class",
                                                 "concept",
                                                 "const",
                                                 "consteval",
                                                 "constexpr",
                                                 "constinit",
                                                 "const_cast",
                                                 "continue",
                                                 "co_await",
                                                 "co_return",
                                                 "co_yield",
                                                 "decltype",
                                                 "default",
                                                 "delete",
                                                 "do",
                                                 "double",
                                                 "dynamic_cast",
                                                 "else",
                                                 "enum",
                                                 "explicit",
                                                 "export",
                                                 "extern",
                                                 "false",
                                                 "float",
                                                 "for",
                                                 "friend",
                                                 "goto",
                                                 "if",
                                                 "inline",
                                                 "int",
                                                 "long",
                                                 "mutable",
                                                 "namespace",
                                                 "new",
                                                 "noexcept",
                                                 "nullptr",
                                                 "operator",
                                                 "private",
                                                 "protected",
                                                 "public",
                                                 "register",
                                                 "reinterpret_cast",
                                                 "requires",
                                                 "return",
                                                 "short",
                                                 "signed",
                                                 "sizeof",
                                                 "static",
                                                 "static_assert",
                                                 "static_cast",
                                                 "struct",
                                                 "switch",
                                                 "template",
                                                 "this",
                                                 "thread_local",
                                                 "throw",
                                                 "true",
                                                 "try",
                                                 "typedef",
                                                 "typeid",
                                                 "typename",
                                                 "union",
                                                 "unsigned",
                                                 "using",
                                                 "virtual",
                                                 "void",
                                                 "volatile",
                                                 "wchar_t",
                                                 "while"};
    return k;
}

bool identifierStart(char c) { return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c & 0x80); }
bool identifierPart(char c) { return identifierStart(c) || (c >= '0' && c <= '9'); }
bool digit(char c) { return c >= '0' && c <= '9'; }

/// Longest operator first: "<<=" before "<<" before "<".
std::size_t punctuatorLength(std::string_view rest) {
    static constexpr std::array<std::string_view, 4> three = {"<=>", "...", "<<=", ">>="};
    static constexpr std::array<std::string_view, 20> two = {
        "::", "->", "++", "--", "<<", ">>", "<=", ">=", "==", "!=",
        "&&", "||", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^="};
    for (std::string_view p : three)
        if (rest.substr(0, 3) == p) return 3;
    for (std::string_view p : two)
        if (rest.substr(0, 2) == p) return 2;
    return 1;
}

}  // namespace

std::vector<CppToken> tokenizeCpp(const std::string& s) {
    std::vector<CppToken> out;
    std::size_t i = 0;
    int line = 1;
    bool lineStart = true;  // only blanks since the last newline: a '#' here starts a directive
    const std::size_t n = s.size();
    auto skipTo = [&](std::size_t end) {
        for (; i < end && i < n; ++i)
            if (s[i] == '\n') ++line;
    };
    while (i < n) {
        const char c = s[i];
        if (c == '\n') {
            ++line, ++i, lineStart = true;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++i;
            continue;
        }
        if (c == '/' && i + 1 < n && s[i + 1] == '/') {
            skipTo(s.find('\n', i) == std::string::npos ? n : s.find('\n', i));
            continue;
        }
        if (c == '/' && i + 1 < n && s[i + 1] == '*') {
            const std::size_t end = s.find("*/", i + 2);
            skipTo(end == std::string::npos ? n : end + 2);
            continue;
        }
        if (c == '#' && lineStart) {  // a directive, with its continuation lines
            while (i < n && !(s[i] == '\n' && s[i - 1] != '\\')) skipTo(i + 1);
            continue;
        }
        lineStart = false;
        CppToken t;
        t.line = line;
        const std::size_t begin = i;
        if (c == 'R' && i + 1 < n && s[i + 1] == '"') {  // R"delim( ... )delim"
            const std::size_t open = s.find('(', i + 2);
            std::string close(1, ')');
            close.append(s, i + 2, open == std::string::npos ? 0 : open - i - 2).push_back('"');
            const std::size_t end = open == std::string::npos ? std::string::npos : s.find(close, open);
            skipTo(end == std::string::npos ? n : end + close.size());
            t.kind = CppToken::Kind::Literal;
        } else if (c == '"' || c == '\'') {
            for (++i; i < n && s[i] != c && s[i] != '\n'; ++i)
                if (s[i] == '\\') ++i;
            ++i;
            t.kind = CppToken::Kind::Literal;
        } else if (digit(c) || (c == '.' && i + 1 < n && digit(s[i + 1]))) {
            // 1e-12, 0x1p-3, 1'000, 2.5f: an exponent's sign belongs to the number.
            for (++i; i < n; ++i) {
                const char p = s[i - 1];
                if (identifierPart(s[i]) || s[i] == '.' || s[i] == '\'') continue;
                if ((s[i] == '-' || s[i] == '+') && (p == 'e' || p == 'E' || p == 'p' || p == 'P')) continue;
                break;
            }
            t.kind = CppToken::Kind::Literal;
        } else if (identifierStart(c)) {
            while (i < n && identifierPart(s[i])) ++i;
            const std::string_view word(s.data() + begin, i - begin);
            t.kind = keywords().count(word) ? CppToken::Kind::Keyword : CppToken::Kind::Identifier;
            if (word == "true" || word == "false" || word == "nullptr") t.kind = CppToken::Kind::Literal;
        } else {
            i += punctuatorLength(std::string_view(s).substr(i));
            t.kind = CppToken::Kind::Punctuator;
        }
        t.text = s.substr(begin, std::min(i, n) - begin);
        out.push_back(std::move(t));
    }
    return out;
}

std::vector<std::string> normalizedBody(const std::vector<CppToken>& body) {
    static const std::set<std::string_view> typeKeywords = {"auto", "bool",     "char",   "double", "float",
                                                            "int",  "long",     "short",  "signed", "unsigned",
                                                            "void", "typename", "wchar_t"};
    std::vector<std::string> t;
    for (const CppToken& token : body) {
        if (token.kind == CppToken::Kind::Keyword && (token.text == "const" || token.text == "constexpr")) continue;
        if (token.kind == CppToken::Kind::Identifier ||
            (token.kind == CppToken::Kind::Keyword && typeKeywords.count(token.text)))
            t.push_back("I");
        else if (token.kind == CppToken::Kind::Literal)
            t.push_back("L");
        else
            t.push_back(token.text);
    }
    std::vector<std::string> out;
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] == "::") continue;                                         // ::name
        if (t[k] == "I" && k + 1 < t.size() && t[k + 1] == "::") continue;  // glm::dot -> dot
        if (!out.empty() && out.back() == "I" && k + 2 < t.size() && t[k] == "<" && t[k + 1] == "I" &&
            t[k + 2] == ">") {
            k += 2;  // Vec3T<Real> -> Vec3T
            continue;
        }
        if (t[k] == "I" && k + 3 < t.size() && t[k + 1] == "(" && t[k + 2] == "L" && t[k + 3] == ")") {
            out.push_back("L");  // Real(2) -> 2
            k += 3;
            continue;
        }
        out.push_back(t[k]);
    }
    return out;
}

std::vector<FunctionBody> functionBodies(const std::string& source, const std::string& file) {
    static const std::set<std::string_view> notFunctions = {"if",      "for",      "while",    "switch",
                                                            "catch",   "return",   "sizeof",   "decltype",
                                                            "alignof", "noexcept", "requires", "static_assert"};
    static const std::set<std::string_view> qualifiers = {"const",   "noexcept", "override", "final",
                                                          "mutable", "&",        "&&"};
    const std::vector<CppToken> tokens = tokenizeCpp(source);
    std::vector<FunctionBody> out;
    std::vector<std::size_t> parens, matchingOpen(tokens.size(), 0);
    int depth = 0, bodyDepth = -1;
    std::size_t bodyStart = 0, nameAt = 0;
    for (std::size_t k = 0; k < tokens.size(); ++k) {
        const std::string& x = tokens[k].text;
        if (tokens[k].kind != CppToken::Kind::Punctuator) continue;
        if (x == "(") {
            parens.push_back(k);
        } else if (x == ")") {
            if (!parens.empty()) matchingOpen[k] = parens.back(), parens.pop_back();
        } else if (x == "{") {
            if (bodyDepth < 0 && k > 0) {
                std::size_t j = k - 1;
                while (j > 0 && qualifiers.count(tokens[j].text)) --j;
                const std::size_t open = matchingOpen[j];
                if (tokens[j].text == ")" && open > 0 && tokens[open - 1].kind == CppToken::Kind::Identifier &&
                    !notFunctions.count(tokens[open - 1].text)) {
                    bodyDepth = depth, bodyStart = k, nameAt = open - 1;
                }
            }
            ++depth;
        } else if (x == "}") {
            --depth;
            if (bodyDepth >= 0 && depth == bodyDepth) {
                const std::vector<CppToken> body(tokens.begin() + long(bodyStart), tokens.begin() + long(k) + 1);
                std::vector<std::string> text;
                for (const CppToken& t : body) text.push_back(t.text);
                out.push_back({file, tokens[nameAt].text, tokens[nameAt].line, normalizedBody(body), std::move(text)});
                bodyDepth = -1;
            }
        }
    }
    return out;
}

}  // namespace lightlab::grading
