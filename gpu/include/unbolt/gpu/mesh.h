// Triangle meshes as the blocking engine sees them: indexed, double precision, in a local frame.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace unbolt::gpu {

using Triangle = std::array<std::uint32_t, 3>;

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Triangle> triangles;
};

struct BoundingBox {
    Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

    bool isEmpty() const { return !(min.array() <= max.array()).all(); }
    void extend(const Eigen::Vector3d& p)
    {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void extend(const BoundingBox& other)
    {
        if (!other.isEmpty()) {
            extend(other.min);
            extend(other.max);
        }
    }
    double diagonal() const { return isEmpty() ? 0.0 : (max - min).norm(); }
};

BoundingBox boundingBox(const TriangleMesh& mesh);

// Twice the triangle's area vector (unnormalized normal, counter-clockwise orientation).
Eigen::Vector3d triangleAreaVector(const TriangleMesh& mesh, const Triangle& triangle);

double surfaceArea(const TriangleMesh& mesh);

// Signed volume enclosed by the mesh (positive for a closed, outward-oriented mesh).
double signedVolume(const TriangleMesh& mesh);

}  // namespace unbolt::gpu
