// ShadingImpl::Fast for core's renderImage (register_fast_shader.hpp).
#include "lightlab/fast/register_fast_shader.hpp"

#include <memory>
#include <mutex>

#include "lightlab/fast/fast_renderer.hpp"
#include "lightlab/render.hpp"

namespace lightlab::fast {

namespace {
/// One renderer for every call: its worker threads and its buffers outlive a frame, which matters
/// to the lab (it renders in bands, many calls a second). Calls are serialised: renderImage may be
/// called from several threads (tests), and one renderer shades one frame at a time.
struct SharedRenderer {
    std::mutex mutex;
    std::unique_ptr<FastRenderer> renderer;
};
}  // namespace

void registerFastShader() {
    auto shared = std::make_shared<SharedRenderer>();
    registerPixelShader(ShadingImpl::Fast,
                        [shared](const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out) {
                            // Read at every call, not at registration: a bad $LIGHTLAB_FAST_VARIANT must fail the
                            // render that uses it, not every command of the program.
                            const FastOptions options = optionsFromEnvironment();
                            std::lock_guard lock(shared->mutex);
                            if (!shared->renderer)
                                shared->renderer = std::make_unique<FastRenderer>(options);
                            else if (shared->renderer->options().approx != options.approx ||
                                     shared->renderer->options().simdTarget != options.simdTarget)
                                shared->renderer->setOptions(options);
                            shared->renderer->shadeLinearOnce(scene, hits, term, out);
                        });
}

}  // namespace lightlab::fast
