#include "app/ui/gpu_texture.hpp"

#include <cstdint>

namespace lightlab::lab::ui {

void GpuTexture::upload(int width, int height, const std::vector<std::uint8_t>& rgba) {
    if (width <= 0 || height <= 0 || rgba.size() < std::size_t(width) * std::size_t(height) * 4) return;
    if (width != width_ || height != height_) {
        if (!texture_.create(unsigned(width), unsigned(height))) return;
        texture_.setSmooth(false);  // nearest: the screen shows core's pixels, unblurred
        width_ = width;
        height_ = height;
    }
    texture_.update(rgba.data());
}

ImTextureID GpuTexture::id() const {
    return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_.getNativeHandle()));
}

}  // namespace lightlab::lab::ui
