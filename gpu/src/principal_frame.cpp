// Principal frames from the area-weighted surface covariance (see principal_frame.h).
#include "unbolt/gpu/principal_frame.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace unbolt::gpu {

void surfaceMoments(const TriangleMesh& mesh, Eigen::Vector3d& centroid, Eigen::Matrix3d& covariance, double& area)
{
    centroid.setZero();
    covariance.setZero();
    area = 0;
    if (mesh.vertices.empty())
        return;
    // Moments about a point inside the mesh's box keep the sums well conditioned.
    const BoundingBox box = boundingBox(mesh);
    const Eigen::Vector3d origin = 0.5 * (box.min + box.max);
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for (const Triangle& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.vertices[t[0]] - origin;
        const Eigen::Vector3d b = mesh.vertices[t[1]] - origin;
        const Eigen::Vector3d c = mesh.vertices[t[2]] - origin;
        const double triangleArea = 0.5 * (b - a).cross(c - a).norm();
        const Eigen::Vector3d sum = a + b + c;
        area += triangleArea;
        first += triangleArea / 3.0 * sum;
        // ∫_T x xᵀ dA = A/12 · (a aᵀ + b bᵀ + c cᵀ + s sᵀ) with s = a + b + c.
        second +=
            triangleArea / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
    }
    if (area <= 0) {
        centroid = origin;
        return;
    }
    const Eigen::Vector3d mean = first / area;
    centroid = origin + mean;
    covariance = second / area - mean * mean.transpose();
}

namespace {

// Per-vertex area weights (a third of each incident triangle), for the sign rule.
std::vector<double> vertexAreas(const TriangleMesh& mesh)
{
    std::vector<double> weights(mesh.vertices.size(), 0.0);
    for (const Triangle& t : mesh.triangles) {
        const double third = triangleAreaVector(mesh, t).norm() / 6.0;
        for (std::uint32_t v : t)
            weights[v] += third;
    }
    return weights;
}

}  // namespace

PrincipalFrame principalFrame(const TriangleMesh& mesh, const PrincipalFrameOptions& options)
{
    PrincipalFrame frame;
    Eigen::Matrix3d covariance;
    surfaceMoments(mesh, frame.centroid, covariance, frame.area);
    if (frame.area <= 0)
        return frame;

    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d lambda = solver.eigenvalues();  // ascending
    const Eigen::Matrix3d vectors = solver.eigenvectors();
    const double tolerance = options.snapTolerance * std::max(lambda.maxCoeff(), 0.0);

    // Clusters of near-equal eigenvalues (ascending order keeps them contiguous).
    std::array<int, 3> cluster{0, 0, 0};
    for (int i = 1; i < 3; ++i)
        cluster[i] = (lambda[i] - lambda[i - 1] <= tolerance) ? cluster[i - 1] : cluster[i - 1] + 1;

    std::array<Eigen::Vector3d, 3> axis;
    std::array<bool, 3> snapped{false, false, false};
    std::array<int, 3> snappedTo{-1, -1, -1};
    for (int i = 0; i < 3;) {
        int j = i;
        while (j < 3 && cluster[j] == cluster[i])
            ++j;
        const int size = j - i;
        if (size == 1) {
            axis[i] = vectors.col(i);
        } else {
            // Project the local axes onto the eigenspace; take the best-aligned ones in turn.
            Eigen::Matrix3d projector = Eigen::Matrix3d::Zero();
            for (int k = i; k < j; ++k)
                projector += vectors.col(k) * vectors.col(k).transpose();
            std::array<int, 3> order{0, 1, 2};
            std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
                return (projector * Eigen::Vector3d::Unit(a)).norm() > (projector * Eigen::Vector3d::Unit(b)).norm();
            });
            std::vector<Eigen::Vector3d> basis;
            for (int k = 0; k < 3 && int(basis.size()) < size; ++k) {
                Eigen::Vector3d candidate = projector * Eigen::Vector3d::Unit(order[k]);
                for (const Eigen::Vector3d& b : basis)
                    candidate -= candidate.dot(b) * b;
                if (candidate.norm() < 1e-6)
                    continue;
                basis.push_back(candidate.normalized());
                snappedTo[i + int(basis.size()) - 1] = order[k];
            }
            for (int k = 0; k < size; ++k) {
                axis[i + k] = basis[k];
                snapped[i + k] = true;
            }
        }
        i = j;
    }

    // Extents along each axis, then order by extent (largest first), ties by variance.
    std::array<double, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k) {
        lo[k] = std::numeric_limits<double>::infinity();
        hi[k] = -lo[k];
    }
    for (const Eigen::Vector3d& v : mesh.vertices)
        for (int k = 0; k < 3; ++k) {
            const double x = (v - frame.centroid).dot(axis[k]);
            lo[k] = std::min(lo[k], x);
            hi[k] = std::max(hi[k], x);
        }
    // Snapped axes of one eigenspace keep the local axes' order when their extents tie.
    std::array<int, 3> order{0, 1, 2};
    const double scale = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const double ea = hi[a] - lo[a], eb = hi[b] - lo[b];
        if (std::abs(ea - eb) > 1e-9 * scale)
            return ea > eb;
        if (cluster[std::size_t(a)] == cluster[std::size_t(b)])
            return false;
        return lambda[a] > lambda[b];
    });

    const std::vector<double> weights = vertexAreas(mesh);
    auto chooseSign = [&](int k) {
        const Eigen::Vector3d& e = axis[k];
        if (snapped[k])
            return e[snappedTo[k]] >= 0 ? 1.0 : -1.0;
        double skew = 0;
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
            const double x = (mesh.vertices[v] - frame.centroid).dot(e);
            skew += weights[v] * x * x * x;
        }
        const double negligible = 1e-9 * frame.area * scale * scale * scale;
        if (std::abs(skew) > negligible)
            return skew > 0 ? 1.0 : -1.0;
        int largest = 0;
        e.cwiseAbs().maxCoeff(&largest);
        return e[largest] >= 0 ? 1.0 : -1.0;
    };
    for (int slot = 0; slot < 2; ++slot) {
        const int k = order[slot];
        frame.axes.col(slot) = chooseSign(k) * axis[k];
        frame.variances[slot] = lambda[k];
    }
    frame.axes.col(2) = frame.axes.col(0).cross(frame.axes.col(1)).normalized();
    frame.variances[2] = lambda[order[2]];
    for (int slot = 0; slot < 3; ++slot) {
        const int k = order[slot];
        const double sign = frame.axes.col(slot).dot(axis[k]) >= 0 ? 1.0 : -1.0;
        frame.extentMin[slot] = sign > 0 ? lo[k] : -hi[k];
        frame.extentMax[slot] = sign > 0 ? hi[k] : -lo[k];
    }
    return frame;
}

}  // namespace unbolt::gpu
