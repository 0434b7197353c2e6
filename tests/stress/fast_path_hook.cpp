#include "fast_path_hook.hpp"

#ifdef LIGHTLAB_HAVE_FAST
#include "lightlab/fast/register_fast_shader.hpp"
#endif

namespace stress {

bool fastPathBuilt() {
#ifdef LIGHTLAB_HAVE_FAST
    return true;
#else
    return false;
#endif
}

void enableFastPathIfBuilt() {
#ifdef LIGHTLAB_HAVE_FAST
    lightlab::fast::registerFastShader();  // plugs it into renderImage as ShadingImpl::Fast
#endif
}

}  // namespace stress
