// The blocking engine's input: shared geometries and the rigidly placed parts that use them.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace unbolt::gpu {

// x_world = rotation * x_local + translation (rotation proper).
struct ScenePart {
    std::uint32_t geometry = 0;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();

    Eigen::Vector3d toWorld(const Eigen::Vector3d& local) const { return rotation * local + translation; }
};

struct Scene {
    std::vector<TriangleMesh> geometries;  // prepared (welded, oriented) meshes, local frames
    std::vector<ScenePart> parts;
    // Parallel to `geometries`, or empty: how far each geometry was already eroded before it came
    // here (a closed copy that model/ eroded in the volume, in model units; 0: not). The engine
    // takes such a geometry, where closed, as eroded by that and does not erode it again.
    std::vector<double> alreadyEroded;

    double alreadyErodedBy(std::size_t geometry) const
    {
        return geometry < alreadyEroded.size() ? alreadyEroded[geometry] : 0.0;
    }
};

BoundingBox worldBoundingBox(const Scene& scene, std::size_t part);
BoundingBox worldBoundingBox(const Scene& scene);

// Radius of the geometry about its local origin (the largest vertex norm).
double radiusAboutOrigin(const TriangleMesh& mesh);

}  // namespace unbolt::gpu
