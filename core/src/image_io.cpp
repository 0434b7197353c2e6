#include "lightlab/image_io.hpp"

#include <stdexcept>

#include <stb_image_write.h>

namespace lightlab {

void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
    if (width <= 0 || height <= 0 || rgba.size() != std::size_t(width) * std::size_t(height) * 4)
        throw std::runtime_error(path + ": cannot write an image of " + std::to_string(width) + "x" +
                                 std::to_string(height) + " from " + std::to_string(rgba.size()) + " bytes");
    if (!stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4))
        throw std::runtime_error(path + ": cannot write the PNG file (does the folder exist, is it writable?)");
}

}  // namespace lightlab
