// World-space measures of assemblies.
#include "unbolt/model/assembly.h"

namespace unbolt::model {

const gpu::TriangleMesh& blockingMesh(const Geometry& geometry)
{
    return geometry.blockingMesh.triangles.empty() ? geometry.mesh : geometry.blockingMesh;
}

gpu::BoundingBox worldBoundingBox(const Assembly& assembly, const Part& part)
{
    gpu::BoundingBox box;
    for (const Eigen::Vector3d& v : assembly.geometries[std::size_t(part.geometry)].mesh.vertices)
        box.extend(part.transform.apply(v));
    return box;
}

gpu::BoundingBox worldBoundingBox(const Assembly& assembly)
{
    gpu::BoundingBox box;
    for (const Part& part : assembly.parts)
        box.extend(worldBoundingBox(assembly, part));
    return box;
}

std::size_t placedTriangleCount(const Assembly& assembly)
{
    std::size_t count = 0;
    for (const Part& part : assembly.parts)
        count += assembly.geometries[std::size_t(part.geometry)].mesh.triangles.size();
    return count;
}

}  // namespace unbolt::model
