// Assembly → blocking scene.
#include "unbolt/model/blocking_scene.h"

namespace unbolt::model {

gpu::Scene blockingScene(const Assembly& assembly)
{
    gpu::Scene scene;
    scene.geometries.reserve(assembly.geometries.size());
    for (const Geometry& geometry : assembly.geometries)
        scene.geometries.push_back(geometry.mesh);
    for (const Part& part : assembly.parts)
        scene.parts.push_back({std::uint32_t(part.geometry), part.transform.rotation, part.transform.translation});
    return scene;
}

}  // namespace unbolt::model
