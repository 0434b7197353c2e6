#include "lightlab/scene.hpp"

namespace lightlab {

const SceneVariant* Scene::findVariant(std::string_view name) const {
    for (const auto& v : variants)
        if (v.name == name) return &v;
    return nullptr;
}

int Scene::findObject(std::string_view name) const {
    for (std::size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) return int(i);
    return -1;
}

}  // namespace lightlab
