#include "field_reader.hpp"

#include <cmath>
#include <cstdio>

namespace lightlab::detail {

std::string jsonTypeName(const Json& v) {
    if (v.is_number()) return "number";
    if (v.is_string()) return "string";
    if (v.is_array()) return "array";
    if (v.is_object()) return "object";
    if (v.is_boolean()) return "boolean";
    return "null";
}

std::string describeValue(const Json& v) {
    std::string text;
    if (v.is_number_float()) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%g", v.get<double>());
        text = buf;
    } else if (v.is_array()) {
        text = "[";
        for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + describeValue(v[i]);
        text += "]";
    } else {
        text = v.dump();
    }
    if (text.size() > 80) text = text.substr(0, 77) + "...";
    return text;
}

FieldReader::FieldReader(const Json& object, std::string file, std::string path)
    : object_(object), file_(std::move(file)), path_(std::move(path)) {
    if (!object_.is_object())
        throw InputError(file_, path_.empty() ? "(top level)" : path_,
                         describeValue(object_) + " is a " + jsonTypeName(object_) + ", expected an object {...}");
}

void FieldReader::fail(const std::string& key, const std::string& problem) const {
    throw InputError(file_, pathOf(key), problem);
}

bool FieldReader::has(const std::string& key) const { return object_.contains(key); }

const Json& FieldReader::raw(const std::string& key) {
    if (!has(key)) fail(key, "missing, this field is required");
    used_.insert(key);
    return object_.at(key);
}

double FieldReader::finiteNumber(const Json& value, const std::string& key) const {
    if (!value.is_number()) fail(key, describeValue(value) + " is a " + jsonTypeName(value) + ", expected a number");
    const double d = value.get<double>();
    if (!std::isfinite(d)) fail(key, describeValue(value) + " is not a finite number");
    return d;
}

double FieldReader::number(const std::string& key) { return finiteNumber(raw(key), key); }
double FieldReader::number(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

double FieldReader::numberInRange(const std::string& key, double fallback, double lo, double hi, bool loOpen,
                                  const std::string& expected) {
    const double d = number(key, fallback);
    if ((loOpen ? !(d > lo) : !(d >= lo)) || !(d <= hi))
        fail(key, describeValue(raw(key)) + " is out of range, expected a number in " + expected);
    return d;
}

int FieldReader::integer(const std::string& key, int fallback, int lo, int hi) {
    if (!has(key)) return fallback;
    const Json& v = raw(key);
    const double d = finiteNumber(v, key);
    if (d != std::floor(d) || d < lo || d > hi)
        fail(key, describeValue(v) + " is not allowed, expected a whole number from " + std::to_string(lo) + " to " +
                      std::to_string(hi));
    return int(d);
}

bool FieldReader::boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const Json& v = raw(key);
    if (!v.is_boolean()) fail(key, describeValue(v) + " is a " + jsonTypeName(v) + ", expected true or false");
    return v.get<bool>();
}

std::string FieldReader::string(const std::string& key) {
    const Json& v = raw(key);
    if (!v.is_string()) fail(key, describeValue(v) + " is a " + jsonTypeName(v) + ", expected a string");
    return v.get<std::string>();
}
std::string FieldReader::string(const std::string& key, const std::string& fallback) {
    return has(key) ? string(key) : fallback;
}

Vec3 FieldReader::vec3(const std::string& key) {
    const Json& v = raw(key);
    if (!v.is_array() || v.size() != 3)
        fail(key, describeValue(v) + " is not allowed, expected an array of 3 numbers [x, y, z]");
    Vec3 out;
    for (int i = 0; i < 3; ++i) {
        if (!v[std::size_t(i)].is_number())
            fail(key, describeValue(v) + " has a " + jsonTypeName(v[std::size_t(i)]) + " at [" + std::to_string(i) +
                          "], expected 3 numbers");
        out[i] = v[std::size_t(i)].get<double>();
        if (!std::isfinite(out[i])) fail(key, describeValue(v) + " has a component that is not a finite number");
        // Beyond this, float (the fast path, the lab) cannot hold squared distances (docs/numerics.md, "Input ranges").
        if (std::abs(out[i]) > kMaxCoordinate)
            fail(key, describeValue(v) + " has a component beyond 1e15, expected components within [-1e15, 1e15]");
    }
    return out;
}
Vec3 FieldReader::vec3(const std::string& key, const Vec3& fallback) { return has(key) ? vec3(key) : fallback; }

Vec3 FieldReader::direction(const std::string& key) {
    const Vec3 v = vec3(key);
    auto unit = tryNormalize(v);
    if (!unit || glm::length(v) < kMinVectorLength)
        fail(key, describeValue(raw(key)) + " has no direction (length 0), expected a non-zero vector");
    return *unit;
}
Vec3 FieldReader::direction(const std::string& key, const Vec3& fallback) {
    return has(key) ? direction(key) : fallback;
}

Color FieldReader::color(const std::string& key) {
    const Json& v = raw(key);
    if (!v.is_array() || v.size() != 3)
        fail(key, describeValue(v) + " is not allowed, expected an RGB colour of 3 numbers [r, g, b]");
    Color c;
    for (int i = 0; i < 3; ++i) {
        const Json& channel = v[std::size_t(i)];
        if (!channel.is_number())
            fail(key, describeValue(v) + " has a " + jsonTypeName(channel) + ", expected 3 numbers");
        c[i] = channel.get<double>();
        if (!std::isfinite(c[i])) fail(key, describeValue(v) + " has a channel that is not a finite number");
        if (c[i] < 0) fail(key, describeValue(v) + " has a negative channel, expected values >= 0 (linear RGB)");
        // Beyond this, I · r_d overflows float (docs/numerics.md, "Input ranges").
        if (c[i] > kMaxColorChannel)
            fail(key, describeValue(v) + " has a channel above 1e30, expected values from 0 to 1e30 (linear RGB)");
    }
    return c;
}
Color FieldReader::color(const std::string& key, const Color& fallback) { return has(key) ? color(key) : fallback; }

void FieldReader::finish(const std::string& allowed) const {
    for (auto it = object_.begin(); it != object_.end(); ++it)
        if (!used_.count(it.key())) fail(it.key(), "unknown field (a typo?), expected one of: " + allowed);
}

}  // namespace lightlab::detail
