// Solid cores: boxes that lie strictly inside a closed part, and what they give for C-space
// obstacles. If A ⊇ a box P and B ⊇ a box Q, then M = B ⊕ (−A) ⊇ Q ⊕ (−P), so a ray that crosses
// that core (with a margin) enters the interior of M: it leaves M again through a primitive
// facing away from its origin, and its coverage sample reads blocked without a traversal
// (DESIGN.md §3, "bound first"). Most rays of far pairs go straight through the core.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <Eigen/Core>

#include <optional>

namespace unbolt::gpu {

// The box {centre + axes·x : |x_k| ≤ half_k}; `axes` is a rotation (columns are the box axes).
struct CoreBox {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d half = Eigen::Vector3d::Zero();

    double volume() const { return 8 * half.prod(); }
};

// An axis-aligned box (in the mesh's frame) inside the closed mesh, kept `margin` away from every
// triangle: grown around the bounding-box centre (or the vertex mean) while no triangle meets
// it, then face by face. Empty when neither point lies inside or the box would be degenerate.
std::optional<CoreBox> solidCore(const TriangleMesh& mesh);

// A box inside C_K = K·G_B ⊕ (−G_A) in A's frame, from the two geometries' cores: their exact
// sum when K maps axes onto axes, otherwise the larger of K·core_B − centre_A and
// K·centre_B − core_A.
std::optional<CoreBox> obstacleCore(const std::optional<CoreBox>& coreA, const std::optional<CoreBox>& coreB,
                                    const Eigen::Matrix3d& k);

// Whether the ray origin + t·direction, t ≥ 0, passes through the box's interior.
bool rayCrossesCore(const CoreBox& core, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

}  // namespace unbolt::gpu
