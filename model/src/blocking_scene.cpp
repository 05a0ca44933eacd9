// Assembly → blocking scene.
#include "unbolt/model/blocking_scene.h"

#include "unbolt/gpu/erosion.h"

namespace unbolt::model {

gpu::Scene blockingScene(const Assembly& assembly)
{
    gpu::Scene scene;
    scene.geometries.reserve(assembly.geometries.size());
    for (const Geometry& geometry : assembly.geometries)
        scene.geometries.push_back(blockingMesh(geometry));
    for (const Part& part : assembly.parts)
        scene.parts.push_back({std::uint32_t(part.geometry), part.transform.rotation, part.transform.translation});
    return scene;
}

gpu::ContactGraph contactGraph(const Assembly& assembly, std::optional<double> epsilon,
                               std::optional<double> contactDelta)
{
    const gpu::Scene scene = blockingScene(assembly);
    const double diagonal = gpu::worldBoundingBox(scene).diagonal();
    if (!contactDelta) {
        std::vector<const gpu::TriangleMesh*> meshes;
        for (const gpu::TriangleMesh& mesh : scene.geometries)
            meshes.push_back(&mesh);
        contactDelta = gpu::defaultContactDelta(epsilon ? *epsilon : gpu::defaultEpsilon(diagonal, meshes), diagonal);
    }
    return gpu::buildContactGraph(scene, {*contactDelta});
}

}  // namespace unbolt::model
