// Assembly → blocking scene.
#include "unbolt/model/blocking_scene.h"

#include "unbolt/gpu/erosion.h"

#include <algorithm>

namespace unbolt::model {

gpu::Scene blockingScene(const Assembly& assembly)
{
    gpu::Scene scene;
    scene.geometries.reserve(assembly.geometries.size());
    scene.alreadyEroded.reserve(assembly.geometries.size());
    for (const Geometry& geometry : assembly.geometries) {
        scene.geometries.push_back(blockingMesh(geometry));
        scene.alreadyEroded.push_back(blockingMeshErosion(geometry));
    }
    for (const Part& part : assembly.parts)
        scene.parts.push_back({std::uint32_t(part.geometry), part.transform.rotation, part.transform.translation});
    return scene;
}

double blockingMeshErosion(const Geometry& geometry)
{
    return geometry.blockingMesh.triangles.empty() ? 0.0 : geometry.closingErosion;
}

double legacyImportErosion(const Assembly& assembly)
{
    const bool perGeometry = std::any_of(assembly.geometries.begin(), assembly.geometries.end(),
                                         [](const Geometry& g) { return blockingMeshErosion(g) > 0; });
    return perGeometry ? 0.0 : assembly.importErosion;
}

double contactDelta(const Assembly& assembly, std::optional<double> epsilon, const gpu::ErosionDefaults& erosion)
{
    const gpu::Scene scene = blockingScene(assembly);
    const double diagonal = gpu::worldBoundingBox(scene).diagonal();
    if (!epsilon) {
        std::vector<const gpu::TriangleMesh*> meshes;
        for (const gpu::TriangleMesh& mesh : scene.geometries)
            meshes.push_back(&mesh);
        epsilon = gpu::defaultEpsilon(diagonal, meshes, erosion);
    }
    return gpu::defaultContactDelta(*epsilon, diagonal) + 2 * legacyImportErosion(assembly);
}

gpu::BlockingSettings blockingSettings(const Assembly& assembly, gpu::BlockingSettings settings)
{
    if (!settings.contactDelta && legacyImportErosion(assembly) > 0)
        settings.contactDelta = contactDelta(assembly, settings.epsilon, settings.erosion);
    return settings;
}

gpu::ContactGraph contactGraph(const Assembly& assembly, std::optional<double> epsilon,
                               std::optional<double> contactDelta)
{
    const double delta = contactDelta ? *contactDelta : model::contactDelta(assembly, epsilon);
    return gpu::buildContactGraph(blockingScene(assembly), {delta});
}

}  // namespace unbolt::model
