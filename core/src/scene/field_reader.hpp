#pragma once
// A strict reader of one JSON object of a scene file: it knows the file and the field path, so
// every error can say "file: lights[2].cutoff_deg: 200 is out of range, expected (0, 180]",
// and it reports fields nobody asked for (a typo must not pass silently; cf. pbrt's unused-parameter
// check).
#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "lightlab/color.hpp"
#include "lightlab/errors.hpp"
#include "lightlab/vector_math.hpp"

namespace lightlab::detail {

using Json = nlohmann::json;

/// The ranges of scene-file numbers that the float paths (fast path, lab) can carry
/// (docs/numerics.md, "Input ranges"): vector components within ±1e15, so that squared distances
/// (≤ 1.2e31) still fit a float; colour channels up to 1e30, so that every colour is a finite float.
inline constexpr double kMaxCoordinate = 1e15;
inline constexpr double kMaxColorChannel = 1e30;

/// Short text of a JSON value for messages ("[0, 0, 0]", "\"spto\"", "1e+999").
std::string describeValue(const Json& value);
/// "number", "string", "array", "object", "boolean", "null".
std::string jsonTypeName(const Json& value);

class FieldReader {
public:
    /// `path` is the field path of this object ("" for the root, "lights[2]", "camera").
    FieldReader(const Json& object, std::string file, std::string path);

    const std::string& file() const { return file_; }
    /// The field path of `key` in this object. An empty key is written "" (as JSON spells it), so that a
    /// message about {"": 1} still names its field (found by fuzz_scene; docs/numerics.md, "Fuzzing").
    std::string pathOf(const std::string& key) const {
        const std::string name = key.empty() ? std::string("\"\"") : key;
        return path_.empty() ? name : path_ + "." + name;
    }
    [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

    bool has(const std::string& key) const;
    const Json& raw(const std::string& key);  ///< marks the key as used; throws when missing

    double number(const std::string& key);
    double number(const std::string& key, double fallback);
    /// A number in [lo, hi] (or (lo, hi] when loOpen). `expected` is the range as people write it.
    double numberInRange(const std::string& key, double fallback, double lo, double hi, bool loOpen,
                         const std::string& expected);
    int integer(const std::string& key, int fallback, int lo, int hi);
    bool boolean(const std::string& key, bool fallback);
    std::string string(const std::string& key);
    std::string string(const std::string& key, const std::string& fallback);

    Vec3 vec3(const std::string& key);
    Vec3 vec3(const std::string& key, const Vec3& fallback);
    /// A vector that must have a direction; returned unit length.
    Vec3 direction(const std::string& key);
    Vec3 direction(const std::string& key, const Vec3& fallback);
    /// A colour with finite, non-negative channels.
    Color color(const std::string& key);
    Color color(const std::string& key, const Color& fallback);

    /// Throws for the first field that was never read; `allowed` lists this object's fields for the message.
    void finish(const std::string& allowed) const;

private:
    double finiteNumber(const Json& value, const std::string& key) const;
    const Json& object_;
    std::string file_, path_;
    mutable std::set<std::string> used_;
};

}  // namespace lightlab::detail
