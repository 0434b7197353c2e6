#pragma once
// Reads numbers out of a fuzzer's bytes (like LLVM's FuzzedDataProvider, which only clang has).
// Past the end it yields zeros, so every input means something.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace fuzzcheck {

class ByteReader {
public:
    ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    /// Any float bit pattern: NaN, ∞, subnormals, -0 included.
    float anyFloat() {
        std::uint32_t bits = 0;
        for (int i = 0; i < 4; ++i) bits = (bits << 8) | byte();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
    /// A finite float: the bit pattern with NaN/∞ mapped to a finite value of the same sign bits.
    float finiteFloat() {
        const float f = anyFloat();
        return std::isfinite(f) ? f : std::copysign(1.5f, f);
    }
    /// A float in [lo, hi] (finite, spread over the range by one byte pair).
    float floatIn(float lo, float hi) {
        const unsigned v = unsigned(byte()) << 8 | byte();
        return lo + (hi - lo) * float(v) / 65535.0f;
    }
    int choice(int count) { return count <= 1 ? 0 : int(byte() % unsigned(count)); }
    bool empty() const { return pos_ >= size_; }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

}  // namespace fuzzcheck
