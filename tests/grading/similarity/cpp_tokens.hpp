#pragma once
/// \file cpp_tokens.hpp
/// C++ source as a token stream for the similarity check (docs/grading.md#similarity): comments,
/// blanks and preprocessor lines dropped, and every function body cut out with the name it has.
#include <string>
#include <vector>

namespace lightlab::grading {

struct CppToken {
    enum class Kind { Identifier, Keyword, Literal, Punctuator };
    Kind kind = Kind::Punctuator;
    std::string text;
    int line = 0;
};

/// The tokens of a C++ source text; never throws (an unterminated comment or literal ends the text).
std::vector<CppToken> tokenizeCpp(const std::string& source);

/// A function definition's body, from its "{" to its "}", and the name before its parameter list.
struct FunctionBody {
    std::string file;  ///< as the caller names it (repository-relative for references)
    std::string name;
    int line = 0;                     ///< of the name
    std::vector<std::string> tokens;  ///< normalizedBody() of the body
    std::vector<std::string> text;    ///< the body's tokens as written (a verbatim copy has the same)
};

/// Every outermost function body of `source` (a lambda or local class inside a body belongs to it).
std::vector<FunctionBody> functionBodies(const std::string& source, const std::string& file);

/// What renaming cannot change: identifiers become "I" (the fundamental type keywords too: a copy
/// may say double where core says Real), literals "L"; qualification (glm::, std::), one-argument
/// template arguments (Vec3T<Real> vs Vec3), functional casts of a literal (Real(2) vs 2.0) and
/// const/constexpr are left out. Keywords and operators stay.
std::vector<std::string> normalizedBody(const std::vector<CppToken>& body);

}  // namespace lightlab::grading
