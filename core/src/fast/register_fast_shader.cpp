// ShadingImpl::Fast for core's renderImage (register_fast_shader.hpp).
#include "lightlab/fast/register_fast_shader.hpp"

#include "lightlab/fast/fast_renderer.hpp"
#include "lightlab/render.hpp"

namespace lightlab::fast {

void registerFastShader() {
    registerPixelShader(ShadingImpl::Fast, [](const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out) {
        shadeBufferFast(scene, hits, term, out, optionsFromEnvironment());
    });
}

}  // namespace lightlab::fast
