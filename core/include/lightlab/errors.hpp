#pragma once
/// \file errors.hpp
#include <stdexcept>
#include <string>

namespace lightlab {

/// Bad input (a scene file, an IES file, a command-line value). The message always names the file,
/// the field path (`lights[2].cutoff_deg`) and the bad value, and says what was expected, e.g.
///   my-scene.json: lights[2].cutoff_deg: 200 is out of range, expected a number in (0, 180]
class InputError : public std::runtime_error {
public:
    InputError(const std::string& file, const std::string& field, const std::string& problem)
        : std::runtime_error(compose(file, field, problem)), file_(file), field_(field) {}
    const std::string& file() const { return file_; }
    const std::string& field() const { return field_; }

private:
    static std::string compose(const std::string& file, const std::string& field, const std::string& problem) {
        std::string m = file.empty() ? std::string("<input>") : file;
        if (!field.empty()) m += ": " + field;
        return m + ": " + problem;
    }
    std::string file_, field_;
};

}  // namespace lightlab
