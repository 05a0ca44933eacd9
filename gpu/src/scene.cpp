// World-space measures of blocking scenes.
#include "unbolt/gpu/scene.h"

namespace unbolt::gpu {

BoundingBox worldBoundingBox(const Scene& scene, std::size_t part)
{
    const ScenePart& p = scene.parts[part];
    BoundingBox box;
    for (const Eigen::Vector3d& v : scene.geometries[p.geometry].vertices)
        box.extend(p.toWorld(v));
    return box;
}

BoundingBox worldBoundingBox(const Scene& scene)
{
    BoundingBox box;
    for (std::size_t p = 0; p < scene.parts.size(); ++p)
        box.extend(worldBoundingBox(scene, p));
    return box;
}

double radiusAboutOrigin(const TriangleMesh& mesh)
{
    double r = 0;
    for (const Eigen::Vector3d& v : mesh.vertices)
        r = std::max(r, v.norm());
    return r;
}

}  // namespace unbolt::gpu
