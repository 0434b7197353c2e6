#include "lightlab/render.hpp"

#include <map>
#include <mutex>
#include <stdexcept>

#include "lightlab/display.hpp"
#include "lightlab/parallel.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab {

template <class Real> ColorT<Real> termOf(const ShadeResultT<Real>& result, Term term) {
    switch (term) {
        case Term::Ambient: return result.ambient;
        case Term::Diffuse: return result.diffuseSum;
        case Term::Specular: return result.specularSum;
        case Term::Total: return result.total;
    }
    return result.total;
}
template ColorT<float> termOf(const ShadeResultT<float>&, Term);
template ColorT<double> termOf(const ShadeResultT<double>&, Term);

void shadeBufferExplained(const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out) {
    if (isSpectral(scene)) return shadeBufferSpectral(scene, hits, term, out);  // per wavelength (E34)
    out.assign(hits.pixels.size(), scene.background);
    parallelFor(hits.pixels.size(), 4096, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const PixelHit& px = hits.pixels[i];
            if (!px.hit()) continue;
            SurfacePointT<double> point{px.position, px.normal, scene.objects[std::size_t(px.object)].material};
            out[i] = termOf(shadeExplained(scene, point), term);
        }
    });
}

namespace {
// The shaders other parts of LightLab provide (fast path, student code). Written once at start-up
// by their registration functions, read afterwards; guarded because tests may register concurrently.
struct ShaderRegistry {
    std::mutex mutex;
    std::map<ShadingImpl, PixelShader> shaders;
};
ShaderRegistry& registry() {
    static ShaderRegistry instance;
    return instance;
}
}  // namespace

void registerPixelShader(ShadingImpl impl, PixelShader shader) {
    std::lock_guard lock(registry().mutex);
    registry().shaders[impl] = std::move(shader);
}

bool hasPixelShader(ShadingImpl impl) {
    if (impl == ShadingImpl::Explained) return true;
    std::lock_guard lock(registry().mutex);
    return registry().shaders.count(impl) > 0;
}

std::vector<std::uint8_t> toRgba8(const Scene& scene, const HitBuffer& hits, const std::vector<Color>& linear, Term) {
    std::vector<std::uint8_t> rgba(linear.size() * 4);
    for (std::size_t i = 0; i < linear.size(); ++i) {
        const Color shown = hits.pixels[i].hit() ? applyDisplay(scene.display, linear[i])
                                                 : applyDisplay(DisplayMode::Clamp, scene.background);
        rgba[4 * i + 0] = toLevel8(shown.r);
        rgba[4 * i + 1] = toLevel8(shown.g);
        rgba[4 * i + 2] = toLevel8(shown.b);
        rgba[4 * i + 3] = 255;
    }
    return rgba;
}

RenderedImage renderImage(const Scene& scene, const HitBuffer& hits, Term term, ShadingImpl impl) {
    RenderedImage image;
    image.width = hits.width;
    image.height = hits.height;
    if (impl == ShadingImpl::Explained) {
        shadeBufferExplained(scene, hits, term, image.linear);
    } else {
        PixelShader shader;
        {
            std::lock_guard lock(registry().mutex);
            auto it = registry().shaders.find(impl);
            if (it != registry().shaders.end()) shader = it->second;
        }
        if (!shader)
            throw std::runtime_error("the '" + std::string(toString(impl)) +
                                     "' implementation is not built into this program");
        image.linear.assign(hits.pixels.size(), scene.background);
        shader(scene, hits, term, image.linear);
        for (std::size_t i = 0; i < hits.pixels.size(); ++i)
            if (!hits.pixels[i].hit()) image.linear[i] = scene.background;
    }
    image.rgba8 = toRgba8(scene, hits, image.linear, term);
    return image;
}

}  // namespace lightlab
