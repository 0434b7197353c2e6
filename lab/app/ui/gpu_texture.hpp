#pragma once
/// \file gpu_texture.hpp
/// An RGBA image on the GPU for ImGui::Image (an sf::Texture; ImGui's OpenGL3 renderer takes the GL
/// texture name as ImTextureID).
#include <cstdint>
#include <vector>

#include <imgui.h>
#include <SFML/Graphics/Texture.hpp>

namespace lightlab::lab::ui {

class GpuTexture {
public:
    /// Upload pixels (width × height × 4 bytes); recreates the texture when the size changes.
    void upload(int width, int height, const std::vector<std::uint8_t>& rgba);
    ImTextureID id() const;
    bool valid() const { return width_ > 0; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    sf::Texture texture_;
    int width_ = 0, height_ = 0;
};

}  // namespace lightlab::lab::ui
