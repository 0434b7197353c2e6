#include "command_line.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "lightlab/errors.hpp"

namespace lightlab::cli {

void usageError(const std::string& field, const std::string& problem) {
    throw InputError(kCommandLine, field, problem);
}

std::optional<std::string> Arguments::take(const std::string& option) {
    for (std::size_t i = 0; i < args_.size(); ++i) {
        if (args_[i] == option) {
            if (i + 1 >= args_.size() || args_[i + 1].rfind("--", 0) == 0) usageError(option, "needs a value");
            std::string value = args_[i + 1];
            args_.erase(args_.begin() + long(i), args_.begin() + long(i) + 2);
            return value;
        }
        if (args_[i].rfind(option + "=", 0) == 0) {
            std::string value = args_[i].substr(option.size() + 1);
            args_.erase(args_.begin() + long(i));
            return value;
        }
    }
    return std::nullopt;
}

bool Arguments::flag(const std::string& option) {
    for (std::size_t i = 0; i < args_.size(); ++i)
        if (args_[i] == option) {
            args_.erase(args_.begin() + long(i));
            return true;
        }
    return false;
}

std::vector<std::string> Arguments::positionals(const std::string& command) const {
    for (const auto& a : args_)
        if (a.size() > 1 && a[0] == '-' && !std::isdigit((unsigned char)a[1]))
            usageError(a, "is not an option of `lightlab " + command + "` (see `lightlab " + command + " --help`)");
    return args_;
}

namespace {
std::vector<double> numbers(const std::string& option, const std::string& text, char sep, std::size_t count,
                            const std::string& form) {
    std::vector<double> out;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, sep)) {
        char* end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !std::isfinite(v)) usageError(option, "'" + text + "' is not " + form);
        out.push_back(v);
    }
    if (out.size() != count) usageError(option, "'" + text + "' is not " + form);
    return out;
}
}  // namespace

Vec3 parseTriple(const std::string& option, const std::string& text) {
    auto v = numbers(option, text, ',', 3, "three numbers X,Y,Z");
    return {v[0], v[1], v[2]};
}

void parsePixel(const std::string& option, const std::string& text, int& x, int& y) {
    auto v = numbers(option, text, ',', 2, "a pixel X,Y");
    if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
        usageError(option, "'" + text + "' is not a pixel X,Y of whole numbers");
    x = int(v[0]);
    y = int(v[1]);
}

void parseSize(const std::string& option, const std::string& text, int& w, int& h) {
    auto v = numbers(option, text, 'x', 2, "a size WxH such as 1024x768");
    if (v[0] < 1 || v[1] < 1 || v[0] > 16384 || v[1] > 16384 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
        usageError(option, "'" + text + "' is not a size WxH of whole numbers from 1 to 16384");
    w = int(v[0]);
    h = int(v[1]);
}

}  // namespace lightlab::cli
