#pragma once
/// \file render.hpp
/// From a hit buffer to an image: which term to show, which implementation shades it.
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "lightlab/hit_buffer.hpp"

namespace lightlab {

/// Which part of the model an image shows (`render --term`).
enum class Term { Ambient, Diffuse, Specular, Total };
std::string_view toString(Term);
std::optional<Term> parseTerm(std::string_view);

/// Which code shades the pixels (`render --impl`).
enum class ShadingImpl { Explained, Fast, Student };
std::string_view toString(ShadingImpl);
std::optional<ShadingImpl> parseShadingImpl(std::string_view);

/// The linear result of a render (before the display step), with its display step applied.
struct RenderedImage {
    int width = 0, height = 0;
    std::vector<Color> linear;        ///< per pixel, row-major; background pixels hold the background
    std::vector<std::uint8_t> rgba8;  ///< after the display step, 8 bits per channel
};

/// Shades the hit buffer's covered pixels with the given term; must fill out[i] for every covered
/// pixel i (others are ignored). Implementations: explained (core), fast (core), student (exercises).
using PixelShader = std::function<void(const Scene&, const HitBuffer&, Term, std::vector<Color>& out)>;

/// The explained path over a whole buffer (double, all cores). Slow, exact: the reference image.
void shadeBufferExplained(const Scene&, const HitBuffer&, Term, std::vector<Color>& out);

/// Make an implementation available to renderImage (the fast path and the student library register
/// themselves from their own code with this; explained is always there).
void registerPixelShader(ShadingImpl, PixelShader);
bool hasPixelShader(ShadingImpl);

/// Shade and apply the display step. Throws std::runtime_error when the implementation is not built.
RenderedImage renderImage(const Scene&, const HitBuffer&, Term = Term::Total, ShadingImpl = ShadingImpl::Explained);

/// The term of one ShadeResult (the colour an image of that term shows at the pixel).
template <class Real> struct ShadeResultT;
template <class Real> ColorT<Real> termOf(const ShadeResultT<Real>&, Term);

/// The displayed 8-bit RGBA image for linear colours (background pixels get the scene's background).
std::vector<std::uint8_t> toRgba8(const Scene&, const HitBuffer&, const std::vector<Color>& linear, Term);

}  // namespace lightlab
