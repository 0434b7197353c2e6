#pragma once
// Small helpers shared by the subcommands: option lookup and value parsing with clear errors.
#include <optional>
#include <string>
#include <vector>

#include "lightlab/vector_math.hpp"

namespace lightlab::cli {

/// The arguments after the subcommand's name.
class Arguments {
public:
    explicit Arguments(std::vector<std::string> args) : args_(std::move(args)) {}
    /// The value after `--name`, if the option is given (removes both from the list).
    std::optional<std::string> take(const std::string& option);
    /// Whether the flag `--name` is given (removes it).
    bool flag(const std::string& option);
    /// The remaining positional arguments; an unknown `--option` left over is an error.
    std::vector<std::string> positionals(const std::string& command) const;

private:
    std::vector<std::string> args_;
};

/// "X,Y,Z" -> vector; throws InputError naming the option.
Vec3 parseTriple(const std::string& option, const std::string& text);
/// "X,Y" -> two integers.
void parsePixel(const std::string& option, const std::string& text, int& x, int& y);
/// "WxH" -> two positive integers.
void parseSize(const std::string& option, const std::string& text, int& w, int& h);

}  // namespace lightlab::cli
