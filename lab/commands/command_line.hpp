#pragma once
// Small helpers shared by the subcommands: option lookup and value parsing with clear errors.
#include <optional>
#include <string>
#include <vector>

#include "lightlab/errors.hpp"
#include "lightlab/vector_math.hpp"

namespace lightlab::cli {

/// The "file" an InputError names when the command line itself is wrong (an unknown option, a
/// missing or malformed value): such an error is wrong usage, exit 2 (usage.hpp), where an error in
/// a scene, an IES file or a preset name is bad input, exit 1.
inline constexpr const char* kCommandLine = "command line";
inline bool isUsageError(const InputError& e) { return e.file() == kCommandLine; }
/// Throws the usage error "command line: FIELD: PROBLEM".
[[noreturn]] void usageError(const std::string& field, const std::string& problem);

/// The arguments after the subcommand's name.
class Arguments {
public:
    explicit Arguments(std::vector<std::string> args) : args_(std::move(args)) {}
    /// The value after `--name`, if the option is given (removes both from the list); a usage error
    /// when no value follows or the next argument is another option.
    std::optional<std::string> take(const std::string& option);
    /// Whether the flag `--name` is given (removes it).
    bool flag(const std::string& option);
    /// The remaining positional arguments; an unknown `--option` left over is an error.
    std::vector<std::string> positionals(const std::string& command) const;

private:
    std::vector<std::string> args_;
};

/// "X,Y,Z" -> vector; a usage error naming the option otherwise.
Vec3 parseTriple(const std::string& option, const std::string& text);
/// "X,Y" -> two integers.
void parsePixel(const std::string& option, const std::string& text, int& x, int& y);
/// "WxH" -> two positive integers.
void parseSize(const std::string& option, const std::string& text, int& w, int& h);

}  // namespace lightlab::cli
