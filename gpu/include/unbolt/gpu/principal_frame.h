// Principal frames of geometries: the area-weighted covariance of the surface, ordered by extent.
#pragma once

#include "unbolt/gpu/mesh.h"

namespace unbolt::gpu {

struct PrincipalFrame {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();   // area-weighted surface centroid
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();   // columns e1, e2, e3; right-handed
    Eigen::Vector3d variances = Eigen::Vector3d::Zero();  // covariance eigenvalue along each axis
    Eigen::Vector3d extentMin = Eigen::Vector3d::Zero();  // vertex extent along each axis,
    Eigen::Vector3d extentMax = Eigen::Vector3d::Zero();  //   relative to the centroid
    double area = 0;

    Eigen::Vector3d extent() const { return extentMax - extentMin; }
    // Principal direction K in 0–5: +e1, −e1, +e2, −e2, +e3, −e3 (DESIGN.md §7).
    Eigen::Vector3d direction(int k) const { return (k % 2 == 0 ? 1.0 : -1.0) * axes.col(k / 2); }
};

// Area-weighted centroid and covariance of the surface: ∫ x dA / A and ∫ (x−c)(x−c)ᵀ dA / A.
void surfaceMoments(const TriangleMesh& mesh, Eigen::Vector3d& centroid, Eigen::Matrix3d& covariance, double& area);

struct PrincipalFrameOptions {
    // Eigenvalues closer than this fraction of the largest are one eigenspace: its axes snap to
    // the local coordinate axes lying closest to it, so symmetric parts get stable frames.
    double snapTolerance = 1e-3;
};

// e1 is the axis of largest extent; signs put more surface on the positive side (third moment),
// else make the largest component positive; e3 = e1 × e2.
PrincipalFrame principalFrame(const TriangleMesh& mesh, const PrincipalFrameOptions& options = {});

}  // namespace unbolt::gpu
