// Basic measures of triangle meshes.
#include "unbolt/gpu/mesh.h"

#include <Eigen/Geometry>

namespace unbolt::gpu {

BoundingBox boundingBox(const TriangleMesh& mesh)
{
    BoundingBox box;
    for (const Eigen::Vector3d& v : mesh.vertices)
        box.extend(v);
    return box;
}

Eigen::Vector3d triangleAreaVector(const TriangleMesh& mesh, const Triangle& triangle)
{
    const Eigen::Vector3d& a = mesh.vertices[triangle[0]];
    const Eigen::Vector3d& b = mesh.vertices[triangle[1]];
    const Eigen::Vector3d& c = mesh.vertices[triangle[2]];
    return (b - a).cross(c - a);
}

double surfaceArea(const TriangleMesh& mesh)
{
    double area = 0;
    for (const Triangle& t : mesh.triangles)
        area += 0.5 * triangleAreaVector(mesh, t).norm();
    return area;
}

double signedVolume(const TriangleMesh& mesh)
{
    // Relative to the first vertex, which keeps the sum well conditioned far from the origin.
    if (mesh.vertices.empty())
        return 0;
    const Eigen::Vector3d origin = mesh.vertices.front();
    double volume = 0;
    for (const Triangle& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.vertices[t[0]] - origin;
        const Eigen::Vector3d b = mesh.vertices[t[1]] - origin;
        const Eigen::Vector3d c = mesh.vertices[t[2]] - origin;
        volume += a.dot(b.cross(c));
    }
    return volume / 6.0;
}

}  // namespace unbolt::gpu
