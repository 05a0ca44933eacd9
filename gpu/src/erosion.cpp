// Mitered erosion with verification (see erosion.h).
#include "unbolt/gpu/erosion.h"

#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace unbolt::gpu {
namespace {

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
    if (a > b)
        std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
}

Eigen::Vector3d unitNormal(const TriangleMesh& mesh, const Triangle& t)
{
    return triangleAreaVector(mesh, t).normalized();
}

// Minimum-norm solution of n_i·d = −ε for the given rows (pseudo-inverse).
Eigen::Vector3d minimumNormEquality(const Eigen::MatrixXd& rows, double epsilon)
{
    const Eigen::VectorXd rhs = Eigen::VectorXd::Constant(rows.rows(), -epsilon);
    return rows.completeOrthogonalDecomposition().solve(rhs);
}

bool feasible(const std::vector<Eigen::Vector3d>& normals, const Eigen::Vector3d& d, double epsilon)
{
    const double slack = 1e-9 * epsilon;
    for (const Eigen::Vector3d& n : normals)
        if (n.dot(d) > -epsilon + slack)
            return false;
    return true;
}

// Faces within the plane tolerance of a vertex's plane share its offset only approximately: a
// long miter moves them a hair less than ε. Lengthening d by that hair keeps every face ≥ ε.
Eigen::Vector3d scaledToEveryFace(const Eigen::Vector3d& d, const std::vector<Eigen::Vector3d>& normals,
                                  const std::vector<std::uint32_t>& faces, double epsilon)
{
    double least = std::numeric_limits<double>::infinity();
    for (const std::uint32_t t : faces)
        least = std::min(least, -normals[t].dot(d));
    return least > 0 && least < epsilon * (1 - 1e-9) ? Eigen::Vector3d(d * (epsilon / least)) : d;
}

}  // namespace

bool miteredDisplacement(const std::vector<Eigen::Vector3d>& normals, double epsilon, Eigen::Vector3d& d)
{
    const int k = int(normals.size());
    if (k == 0) {
        d.setZero();
        return false;
    }
    // Fast paths for the common cases: a flat face, an edge, a corner of three planes.
    if (k == 1) {
        d = -epsilon * normals[0];
        return true;
    }
    if (k == 2) {
        const double c = normals[0].dot(normals[1]);
        if (c > -1 + 1e-9) {
            d = -epsilon / (1 + c) * (normals[0] + normals[1]);
            return true;
        }
        return false;  // opposite planes: a sheet of zero thickness
    }
    if (k == 3) {
        Eigen::Matrix3d n;
        n << normals[0].transpose(), normals[1].transpose(), normals[2].transpose();
        if (std::abs(n.determinant()) > 1e-6) {
            d = n.inverse() * Eigen::Vector3d::Constant(-epsilon);
            return true;
        }
    }
    Eigen::MatrixXd rows(k, 3);
    for (int i = 0; i < k; ++i)
        rows.row(i) = normals[std::size_t(i)].transpose();
    // All planes active: the exact miter when it exists, else least squares.
    d = minimumNormEquality(rows, epsilon);
    const double residual = (rows * d + Eigen::VectorXd::Constant(k, epsilon)).cwiseAbs().maxCoeff();
    if (residual <= 1e-9 * epsilon || feasible(normals, d, epsilon))
        return feasible(normals, d, epsilon);
    // The minimum-norm point of {d : N d ≤ −ε} has one to three active planes: try them all.
    double bestNorm = std::numeric_limits<double>::infinity();
    Eigen::Vector3d best = d;
    auto tryActive = [&](std::initializer_list<int> active) {
        Eigen::MatrixXd subset(int(active.size()), 3);
        int r = 0;
        for (int i : active)
            subset.row(r++) = normals[std::size_t(i)].transpose();
        const Eigen::Vector3d candidate = minimumNormEquality(subset, epsilon);
        const double subsetResidual =
            (subset * candidate + Eigen::VectorXd::Constant(subset.rows(), epsilon)).cwiseAbs().maxCoeff();
        if (subsetResidual <= 1e-9 * epsilon && candidate.norm() < bestNorm && feasible(normals, candidate, epsilon)) {
            bestNorm = candidate.norm();
            best = candidate;
        }
    };
    for (int i = 0; i < k; ++i) {
        tryActive({i});
        for (int j = i + 1; j < k; ++j) {
            tryActive({i, j});
            for (int l = j + 1; l < k; ++l)
                tryActive({i, j, l});
        }
    }
    if (!std::isfinite(bestNorm))
        return false;
    d = best;
    return true;
}

std::vector<std::uint32_t> planarFaces(const TriangleMesh& mesh, double angleTolerance, double distanceTolerance)
{
    const std::size_t n = mesh.triangles.size();
    std::vector<Eigen::Vector3d> normals(n);
    for (std::size_t t = 0; t < n; ++t)
        normals[t] = unitNormal(mesh, mesh.triangles[t]);
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edgeTriangles;
    edgeTriangles.reserve(3 * n);
    for (std::uint32_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k)
            edgeTriangles[edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])].push_back(t);

    const double cosTolerance = std::cos(angleTolerance);
    constexpr std::uint32_t kUnassigned = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> face(n, kUnassigned);
    std::uint32_t next = 0;
    std::vector<std::uint32_t> queue;
    for (std::uint32_t seed = 0; seed < n; ++seed) {
        if (face[seed] != kUnassigned)
            continue;
        const Eigen::Vector3d& normal = normals[seed];
        const double offset = normal.dot(mesh.vertices[mesh.triangles[seed][0]]);
        face[seed] = next;
        queue.assign(1, seed);
        for (std::size_t head = 0; head < queue.size(); ++head) {
            const Triangle& tri = mesh.triangles[queue[head]];
            for (int k = 0; k < 3; ++k)
                for (std::uint32_t other : edgeTriangles[edgeKey(tri[k], tri[(k + 1) % 3])]) {
                    if (face[other] != kUnassigned || normals[other].dot(normal) < cosTolerance)
                        continue;
                    const Triangle& o = mesh.triangles[other];
                    bool coplanar = true;
                    for (std::uint32_t v : o)
                        coplanar = coplanar && std::abs(normal.dot(mesh.vertices[v]) - offset) <= distanceTolerance;
                    if (!coplanar)
                        continue;
                    face[other] = next;
                    queue.push_back(other);
                }
        }
        ++next;
    }
    return face;
}

ErodedMesh erodeMesh(const TriangleMesh& mesh, bool closed, const ErosionOptions& options)
{
    ErodedMesh result;
    result.mesh = mesh;
    ErosionReport& report = result.report;
    report.epsilon = options.epsilon;
    if (!closed) {
        report.status = ErosionStatus::NeedsVolumetricRepair;
        report.problem = "open or non-manifold geometry cannot be offset per vertex";
        return result;
    }
    if (options.epsilon <= 0)
        return result;
    const double epsilon = options.epsilon;

    // Distinct plane normals around each vertex.
    const std::size_t triangleCount = mesh.triangles.size();
    std::vector<Eigen::Vector3d> normals(triangleCount);
    std::vector<std::vector<std::uint32_t>> incident(mesh.vertices.size());
    for (std::uint32_t t = 0; t < triangleCount; ++t) {
        normals[t] = unitNormal(mesh, mesh.triangles[t]);
        for (std::uint32_t v : mesh.triangles[t])
            incident[v].push_back(t);
    }
    const double cosTolerance = std::cos(options.planeAngleTolerance);
    std::vector<Eigen::Vector3d> displacement(mesh.vertices.size(), Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> planes;
    std::vector<char> kept(mesh.vertices.size(), 0);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        planes.clear();
        for (std::uint32_t t : incident[v]) {
            bool known = false;
            for (const Eigen::Vector3d& p : planes)
                known = known || p.dot(normals[t]) >= cosTolerance;
            if (!known)
                planes.push_back(normals[t]);
        }
        Eigen::Vector3d d;
        if (!miteredDisplacement(planes, epsilon, d)) {
            // A saddle with no inward move: any move would go outward of one of its faces, so
            // it stays, and its faces move less than ε there (but never outward).
            ++report.infeasibleVertices;
            kept[v] = 1;
            continue;
        }
        displacement[v] = scaledToEveryFace(d, normals, incident[v], epsilon);
        result.mesh.vertices[v] += displacement[v];
    }

    // Verify: each face plane moved at least ε at each of its vertices, nothing turned over.
    report.minimumFaceOffset = std::numeric_limits<double>::infinity();
    for (std::uint32_t t = 0; t < triangleCount; ++t) {
        double least = std::numeric_limits<double>::infinity();
        bool atKeptVertex = false;
        for (std::uint32_t v : mesh.triangles[t]) {
            least = std::min(least, -normals[t].dot(displacement[v]));
            atKeptVertex = atKeptVertex || kept[v];
        }
        report.minimumFaceOffset = std::min(report.minimumFaceOffset, least);
        if (least < epsilon * (1 - 1e-6) && !atKeptVertex)
            ++report.facesBelowEpsilon;
        if (triangleAreaVector(result.mesh, mesh.triangles[t]).dot(normals[t]) <= 0)
            ++report.invertedTriangles;
    }
    // Flat faces made of several triangles must stay flat: every vertex on the same offset.
    const double diagonal = boundingBox(mesh).diagonal();
    const std::vector<std::uint32_t> face = planarFaces(mesh, options.planeAngleTolerance, 1e-9 * diagonal);
    {
        std::unordered_map<std::uint32_t, std::pair<double, double>> range;  // face → min/max offset
        std::unordered_map<std::uint32_t, int> size;
        for (std::uint32_t t = 0; t < triangleCount; ++t) {
            ++size[face[t]];
            auto [it, inserted] = range.try_emplace(face[t], std::numeric_limits<double>::infinity(),
                                                    -std::numeric_limits<double>::infinity());
            for (std::uint32_t v : mesh.triangles[t]) {
                const double moved = normals[t].dot(displacement[v]);
                it->second.first = std::min(it->second.first, moved);
                it->second.second = std::max(it->second.second, moved);
            }
        }
        for (const auto& [id, minmax] : range)
            if (size[id] > 1 && minmax.second - minmax.first > 1e-6 * epsilon)
                ++report.bentPlanarFaces;
    }
    if (options.checkSelfIntersection && report.invertedTriangles == 0) {
        const TriangleBvh bvh(result.mesh);
        for (std::uint32_t t = 0; t < triangleCount; ++t) {
            const Triangle& tri = result.mesh.triangles[t];
            const TriangleVertices a = bvh.triangle(t);
            BoundingBox box;
            box.extend(a.a);
            box.extend(a.b);
            box.extend(a.c);
            bvh.forEachOverlapping(box, [&](std::uint32_t other) {
                if (other <= t)
                    return;
                const Triangle& o = result.mesh.triangles[other];
                for (std::uint32_t x : tri)
                    for (std::uint32_t y : o)
                        if (x == y)
                            return;  // adjacent triangles meet by construction
                if (trianglesIntersect(a, bvh.triangle(other)))
                    ++report.selfIntersections;
            });
        }
    }
    report.thinnerThanTwoEpsilon = report.invertedTriangles > 0 || report.selfIntersections > 0;
    if (report.facesBelowEpsilon > 0 || report.thinnerThanTwoEpsilon) {
        report.status = ErosionStatus::Failed;
        if (report.thinnerThanTwoEpsilon)
            report.problem = "thinner than 2ε: the offset folds over (" + std::to_string(report.invertedTriangles) +
                             " inverted triangles, " + std::to_string(report.selfIntersections) +
                             " self-intersections)";
        else
            report.problem = std::to_string(report.facesBelowEpsilon) + " faces moved less than ε";
    }
    return result;
}

}  // namespace unbolt::gpu

#include "unbolt/gpu/principal_frame.h"

namespace unbolt::gpu {

double tessellationSagitta(const TriangleMesh& mesh, double curvedAngleLimit)
{
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edgeTriangles;
    edgeTriangles.reserve(3 * mesh.triangles.size());
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            edgeTriangles[edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])].push_back(t);
    double sagitta = 0;
    for (const auto& [key, triangles] : edgeTriangles) {
        if (triangles.size() != 2)
            continue;
        const Eigen::Vector3d a = triangleAreaVector(mesh, mesh.triangles[triangles[0]]);
        const Eigen::Vector3d b = triangleAreaVector(mesh, mesh.triangles[triangles[1]]);
        const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
        if (!(angle > 1e-6 && angle <= curvedAngleLimit))
            continue;
        const Eigen::Vector3d& p = mesh.vertices[std::uint32_t(key >> 32)];
        const Eigen::Vector3d& q = mesh.vertices[std::uint32_t(key & 0xffffffffu)];
        const double length = (q - p).norm();
        if (length <= 0)
            continue;
        const double chord = std::min(a.norm(), b.norm()) / length;  // 2·area / |edge|
        sagitta = std::max(sagitta, chord * angle / 8.0);
    }
    return sagitta;
}

double defaultEpsilon(double assemblyDiagonal, const std::vector<const TriangleMesh*>& geometries,
                      const ErosionDefaults& defaults)
{
    double sagitta = 0;
    for (const TriangleMesh* mesh : geometries)
        sagitta = std::max(sagitta, tessellationSagitta(*mesh, defaults.curvedAngleLimit));
    return std::max(defaults.relativeToDiagonal * assemblyDiagonal, defaults.sagittaFactor * sagitta);
}

double wallThickness(const TriangleMesh& closed, double percentile)
{
    // Enough rays for a robust percentile; big meshes are sampled evenly by index.
    constexpr std::size_t kMaximumRays = 4096;
    const std::size_t stride = std::max<std::size_t>(1, closed.triangles.size() / kMaximumRays);
    const TriangleBvh bvh(closed);
    const double diagonal = boundingBox(closed).diagonal();
    std::vector<std::pair<double, double>> samples;  // distance across, face area
    double totalArea = 0;
    for (std::size_t t = 0; t < closed.triangles.size(); t += stride) {
        const Eigen::Vector3d area = triangleAreaVector(closed, closed.triangles[t]);
        if (!(area.norm() > 0))
            continue;
        const TriangleVertices v = bvh.triangle(std::uint32_t(t));
        const Eigen::Vector3d inward = -area.normalized();
        // Start a hair inside so that the face itself is not the hit.
        const Eigen::Vector3d origin = (v.a + v.b + v.c) / 3 + 1e-9 * diagonal * inward;
        const double across = bvh.raycast(origin, inward, 2 * diagonal);
        if (across > 0) {
            samples.emplace_back(across + 1e-9 * diagonal, area.norm());
            totalArea += area.norm();
        }
    }
    if (samples.empty())
        return std::numeric_limits<double>::infinity();
    std::sort(samples.begin(), samples.end());
    double below = 0;
    for (const auto& [across, area] : samples) {
        below += area;
        if (below >= percentile * totalArea)
            return across;
    }
    return samples.back().first;
}

double epsilonCap(const TriangleMesh& mesh, const ErosionDefaults& defaults)
{
    const PrincipalFrame frame = principalFrame(mesh);
    return std::min(defaults.partCapFraction * frame.extent().minCoeff(),
                    defaults.wallCapFraction * wallThickness(mesh, defaults.wallPercentile));
}

double ownEpsilon(const TriangleMesh& mesh, const ErosionDefaults& defaults)
{
    return defaults.sagittaFactor * tessellationSagitta(mesh, defaults.curvedAngleLimit);
}

}  // namespace unbolt::gpu
