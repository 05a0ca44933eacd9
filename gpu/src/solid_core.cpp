// Solid cores of closed meshes and of C-space obstacles (see solid_core.h).
#include "unbolt/gpu/solid_core.h"

#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace unbolt::gpu {
namespace {

// Separating-axis test of a triangle against the box centre ± half (Akenine-Möller's 13 axes).
// Touching counts as meeting.
bool triangleMeetsBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const TriangleVertices& t)
{
    const Eigen::Vector3d v[3] = {t.a - centre, t.b - centre, t.c - centre};
    for (int k = 0; k < 3; ++k) {
        const double lo = std::min({v[0][k], v[1][k], v[2][k]}), hi = std::max({v[0][k], v[1][k], v[2][k]});
        if (lo > half[k] || hi < -half[k])
            return false;
    }
    const auto separates = [&](const Eigen::Vector3d& axis) {
        const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
        const double r = half.dot(axis.cwiseAbs());
        return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
    };
    if (separates((v[1] - v[0]).cross(v[2] - v[0])))
        return false;
    const Eigen::Vector3d edges[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    for (const Eigen::Vector3d& e : edges)
        for (int k = 0; k < 3; ++k)
            if (separates(Eigen::Vector3d::Unit(k).cross(e)))
                return false;
    return true;
}

// Whether no triangle of the tree meets [lo, hi] grown by `margin`.
bool boxIsClear(const TriangleBvh& tree, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double margin)
{
    BoundingBox box;
    box.min = lo.array() - margin;
    box.max = hi.array() + margin;
    const Eigen::Vector3d centre = 0.5 * (box.min + box.max), half = 0.5 * (box.max - box.min);
    bool clear = true;
    tree.forEachOverlapping(box, [&](std::uint32_t t) {
        if (clear && triangleMeetsBox(centre, half, tree.triangle(t)))
            clear = false;
    });
    return clear;
}

// Parity along two unrelated generic directions: both must say inside.
bool surelyInside(const TriangleBvh& tree, const Eigen::Vector3d& p)
{
    if (!isInsideClosedMesh(tree, p))
        return false;
    int crossings = 0;
    tree.forEachRayHit(p, Eigen::Vector3d(-0.3141592653589793, 0.8602540378443865, -0.4014257279586958).normalized(),
                       [&](std::uint32_t) { ++crossings; });
    return crossings % 2 == 1;
}

constexpr int kSearchSteps = 20;

}  // namespace

std::optional<CoreBox> solidCore(const TriangleMesh& mesh)
{
    if (mesh.triangles.empty())
        return std::nullopt;
    const BoundingBox bounds = boundingBox(mesh);
    const double diagonal = (bounds.max - bounds.min).norm();
    if (!(diagonal > 0) || !std::isfinite(diagonal))
        return std::nullopt;
    const double margin = 1e-6 * diagonal;
    const TriangleBvh tree(mesh);

    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : mesh.vertices)
        mean += v;
    mean /= double(mesh.vertices.size());
    const Eigen::Vector3d candidates[2] = {0.5 * (bounds.min + bounds.max), mean};
    for (const Eigen::Vector3d& centre : candidates) {
        if (!boxIsClear(tree, centre, centre, margin) || !surelyInside(tree, centre))
            continue;
        // Uniform growth towards the bounding box, then each face on its own.
        double grown = 0, shrunk = 1;
        const auto scaled = [&](double s, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
            lo = centre + s * (bounds.min - centre);
            hi = centre + s * (bounds.max - centre);
        };
        Eigen::Vector3d lo, hi;
        for (int step = 0; step < kSearchSteps; ++step) {
            const double s = 0.5 * (grown + shrunk);
            scaled(s, lo, hi);
            (boxIsClear(tree, lo, hi, margin) ? grown : shrunk) = s;
        }
        scaled(grown, lo, hi);
        for (int round = 0; round < 2; ++round)
            for (int face = 0; face < 6; ++face) {
                const int k = face / 2;
                const bool upper = face % 2 == 1;
                double& coordinate = upper ? hi[k] : lo[k];
                double reached = coordinate, limit = upper ? bounds.max[k] : bounds.min[k];
                for (int step = 0; step < kSearchSteps; ++step) {
                    coordinate = 0.5 * (reached + limit);
                    (boxIsClear(tree, lo, hi, margin) ? reached : limit) = coordinate;
                }
                coordinate = reached;
            }
        CoreBox core;
        core.centre = 0.5 * (lo + hi);
        core.half = 0.5 * (hi - lo);
        if (core.half.minCoeff() > margin)
            return core;
    }
    return std::nullopt;
}

std::optional<CoreBox> obstacleCore(const std::optional<CoreBox>& coreA, const std::optional<CoreBox>& coreB,
                                    const Eigen::Matrix3d& k)
{
    if (!coreA || !coreB)
        return std::nullopt;
    const Eigen::Matrix3d rotatedB = k * coreB->axes;
    // Nearest signed permutation of B's rotated axes; K itself comes from placements and may
    // miss it by rounding, which the core absorbs by shrinking.
    Eigen::Matrix3d permutation = Eigen::Matrix3d::Zero();
    for (int c = 0; c < 3; ++c) {
        Eigen::Index r = 0;
        rotatedB.col(c).cwiseAbs().maxCoeff(&r);
        permutation(r, c) = rotatedB(r, c) > 0 ? 1 : -1;
    }
    const double deviation = (rotatedB - permutation).cwiseAbs().maxCoeff();
    CoreBox core;
    if (deviation < 1e-9 && coreA->axes.isIdentity(0)) {
        core.centre = k * coreB->centre - coreA->centre;
        core.half = coreA->half + permutation.cwiseAbs() * coreB->half;
        core.half.array() -= 3 * deviation * coreB->half.norm();
        if (core.half.minCoeff() <= 0)
            return std::nullopt;
        return core;
    }
    // K·core_B − centre_A or K·centre_B − core_A, whichever is larger.
    if (coreB->volume() >= coreA->volume()) {
        core.centre = k * coreB->centre - coreA->centre;
        core.axes = rotatedB;
        core.half = coreB->half;
    } else {
        core.centre = k * coreB->centre - coreA->centre;
        core.axes = coreA->axes;
        core.half = coreA->half;
    }
    return core;
}

bool rayCrossesCore(const CoreBox& core, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction)
{
    const Eigen::Vector3d o = core.axes.transpose() * (origin - core.centre);
    const Eigen::Vector3d d = core.axes.transpose() * direction;
    double enter = 0, leave = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0) {
            if (std::abs(o[k]) >= core.half[k])
                return false;
            continue;
        }
        double a = (-core.half[k] - o[k]) / d[k], b = (core.half[k] - o[k]) / d[k];
        if (a > b)
            std::swap(a, b);
        enter = std::max(enter, a);
        leave = std::min(leave, b);
    }
    return leave > enter;
}

}  // namespace unbolt::gpu
