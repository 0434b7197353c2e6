#pragma once
/// \file image_io.hpp
#include <cstdint>
#include <string>
#include <vector>

namespace lightlab {

/// Write 8-bit RGBA pixels (row-major, top-left first) as PNG. Throws std::runtime_error naming the
/// file when it cannot be written.
void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);

}  // namespace lightlab
