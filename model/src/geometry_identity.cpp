// Canonical-form duplicate detection for geometries (see geometry_identity.h).
#include "unbolt/model/geometry_identity.h"

#include "unbolt/gpu/principal_frame.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace unbolt::model {
namespace {

// Bounds the rigid motions tried for very symmetric meshes; an unconfirmed pair only costs reuse.
constexpr int kMaximumCandidateFrames = 512;

struct Cell {
    std::int64_t x, y, z;
    bool operator==(const Cell&) const = default;
};
struct CellHash {
    std::size_t operator()(const Cell& c) const
    {
        return std::size_t(c.x * 73856093ll ^ c.y * 19349663ll ^ c.z * 83492791ll);
    }
};

class VertexGrid {
public:
    VertexGrid(const std::vector<Eigen::Vector3d>& vertices, double tolerance)
        : m_vertices(vertices), m_cell(std::max(tolerance, 1e-300)), m_tolerance(tolerance)
    {
        for (std::uint32_t i = 0; i < vertices.size(); ++i)
            m_grid[cellOf(vertices[i])].push_back(i);
    }

    // The vertex within tolerance of p, or -1.
    long find(const Eigen::Vector3d& p) const
    {
        const Cell c = cellOf(p);
        long best = -1;
        double bestDistance = m_tolerance * m_tolerance;
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz) {
                    auto it = m_grid.find(Cell{c.x + dx, c.y + dy, c.z + dz});
                    if (it == m_grid.end())
                        continue;
                    for (std::uint32_t i : it->second) {
                        const double d = (m_vertices[i] - p).squaredNorm();
                        if (d <= bestDistance) {
                            bestDistance = d;
                            best = long(i);
                        }
                    }
                }
        return best;
    }

private:
    Cell cellOf(const Eigen::Vector3d& p) const
    {
        return Cell{std::int64_t(std::floor(p.x() / m_cell)), std::int64_t(std::floor(p.y() / m_cell)),
                    std::int64_t(std::floor(p.z() / m_cell))};
    }

    const std::vector<Eigen::Vector3d>& m_vertices;
    double m_cell;
    double m_tolerance;
    std::unordered_map<Cell, std::vector<std::uint32_t>, CellHash> m_grid;
};

Eigen::Vector3d vertexCentroid(const gpu::TriangleMesh& mesh)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : mesh.vertices)
        sum += v;
    return sum / double(std::max<std::size_t>(mesh.vertices.size(), 1));
}

// Two anchors that fix a frame: the farthest vertex from the centroid, then the vertex farthest
// from the line through the centroid and the first.
std::pair<std::size_t, std::size_t> anchors(const gpu::TriangleMesh& mesh, const Eigen::Vector3d& centroid)
{
    std::size_t first = 0, second = 0;
    double best = -1;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const double d = (mesh.vertices[i] - centroid).squaredNorm();
        if (d > best) {
            best = d;
            first = i;
        }
    }
    const Eigen::Vector3d axis = (mesh.vertices[first] - centroid).normalized();
    best = -1;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Eigen::Vector3d r = mesh.vertices[i] - centroid;
        const double d = (r - r.dot(axis) * axis).squaredNorm();
        if (d > best) {
            best = d;
            second = i;
        }
    }
    return {first, second};
}

// The orthonormal frame spanned by two anchor offsets (columns), or nullopt if they are parallel.
std::optional<Eigen::Matrix3d> anchorFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    const double scale = a.norm() * b.norm();
    const Eigen::Vector3d normal = a.cross(b);
    if (!(normal.norm() > 1e-9 * scale))
        return std::nullopt;
    Eigen::Matrix3d frame;
    frame.col(0) = a.normalized();
    frame.col(2) = normal.normalized();
    frame.col(1) = frame.col(2).cross(frame.col(0));
    return frame;
}

using CanonicalTriangle = std::array<std::uint32_t, 3>;

CanonicalTriangle rotateToSmallest(CanonicalTriangle t)
{
    while (t[0] > t[1] || t[0] > t[2])
        t = {t[1], t[2], t[0]};
    return t;
}

bool sameTriangles(const gpu::TriangleMesh& reference, const gpu::TriangleMesh& other,
                   const std::vector<std::uint32_t>& otherToReference)
{
    std::vector<CanonicalTriangle> a, b;
    a.reserve(reference.triangles.size());
    b.reserve(other.triangles.size());
    for (const gpu::Triangle& t : reference.triangles)
        a.push_back(rotateToSmallest(t));
    for (const gpu::Triangle& t : other.triangles)
        b.push_back(rotateToSmallest({otherToReference[t[0]], otherToReference[t[1]], otherToReference[t[2]]}));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    return a == b;
}

// The rigid motions T with other ≈ T(reference), at most `limit` of them, in the order the
// anchor candidates give them; `triangles`: the triangles must correspond too, else only the
// vertices.
std::vector<RigidTransform> matches(const gpu::TriangleMesh& reference, const gpu::TriangleMesh& other,
                                    double tolerance, std::size_t limit, bool triangles)
{
    std::vector<RigidTransform> found;
    if (reference.vertices.size() != other.vertices.size() || reference.triangles.size() != other.triangles.size() ||
        reference.vertices.size() < 3)
        return found;
    const Eigen::Vector3d cr = vertexCentroid(reference);
    const Eigen::Vector3d co = vertexCentroid(other);
    const auto [r1, r2] = anchors(reference, cr);
    const Eigen::Vector3d a1 = reference.vertices[r1] - cr, a2 = reference.vertices[r2] - cr;
    const std::optional<Eigen::Matrix3d> referenceFrame = anchorFrame(a1, a2);
    if (!referenceFrame)
        return found;

    // Candidate images of the anchors: vertices of `other` with the same distances.
    const double slack = 4 * tolerance;
    const Eigen::Vector3d lineAxis = a1.normalized();
    const double d1 = a1.norm(), dLine = (a2 - a2.dot(lineAxis) * lineAxis).norm(), d12 = (a2 - a1).norm();
    std::vector<std::size_t> first, second;
    for (std::size_t i = 0; i < other.vertices.size(); ++i) {
        const double d = (other.vertices[i] - co).norm();
        if (std::abs(d - d1) <= slack)
            first.push_back(i);
        if (std::abs(d - a2.norm()) <= slack)
            second.push_back(i);
    }

    const VertexGrid grid(reference.vertices, tolerance);
    std::vector<std::uint32_t> otherToReference(other.vertices.size());
    std::vector<char> hit(reference.vertices.size());
    int tried = 0;
    for (std::size_t b1 : first) {
        const Eigen::Vector3d v1 = other.vertices[b1] - co;
        const Eigen::Vector3d axis = v1.normalized();
        for (std::size_t b2 : second) {
            const Eigen::Vector3d v2 = other.vertices[b2] - co;
            if (std::abs((v2 - v1).norm() - d12) > slack || std::abs((v2 - v2.dot(axis) * axis).norm() - dLine) > slack)
                continue;
            const std::optional<Eigen::Matrix3d> otherFrame = anchorFrame(v1, v2);
            if (!otherFrame)
                continue;
            if (++tried > kMaximumCandidateFrames)
                return found;
            // other = R (reference − cr) + co, and its inverse maps other's vertices back.
            const Eigen::Matrix3d rotation = *otherFrame * referenceFrame->transpose();
            std::fill(hit.begin(), hit.end(), 0);
            bool matches = true;
            for (std::size_t i = 0; i < other.vertices.size() && matches; ++i) {
                const Eigen::Vector3d back = rotation.transpose() * (other.vertices[i] - co) + cr;
                const long j = grid.find(back);
                matches = j >= 0 && !hit[std::size_t(j)];
                if (matches) {
                    hit[std::size_t(j)] = 1;
                    otherToReference[i] = std::uint32_t(j);
                }
            }
            if (matches && (!triangles || sameTriangles(reference, other, otherToReference))) {
                found.push_back({rotation, co - rotation * cr});
                if (found.size() == limit)
                    return found;
            }
        }
    }
    return found;
}

}  // namespace

std::optional<RigidTransform> matchGeometry(const gpu::TriangleMesh& reference, const gpu::TriangleMesh& other,
                                            double tolerance)
{
    const std::vector<RigidTransform> found = matches(reference, other, tolerance, 1, true);
    return found.empty() ? std::nullopt : std::optional<RigidTransform>(found.front());
}

std::vector<RigidTransform> geometrySymmetries(const gpu::TriangleMesh& mesh, double tolerance)
{
    std::vector<RigidTransform> symmetries =
        matches(mesh, mesh, tolerance, std::size_t(kMaximumCandidateFrames), false);
    const auto distance = [](const RigidTransform& t) {
        return (t.rotation - Eigen::Matrix3d::Identity()).norm() + t.translation.norm();
    };
    const auto identity = std::min_element(symmetries.begin(), symmetries.end(),
                                           [&](const auto& a, const auto& b) { return distance(a) < distance(b); });
    if (identity == symmetries.end())
        return {RigidTransform{}};
    std::iter_swap(symmetries.begin(), identity);
    symmetries.front() = RigidTransform{};  // exactly
    return symmetries;
}

int mergeIdenticalGeometries(Assembly& assembly)
{
    // Signature: counts and the rotation-invariant covariance eigenvalues and area, rounded so
    // that float noise in the file does not split a bucket (a near-miss only costs reuse).
    struct Signature {
        std::size_t vertices, triangles;
        long long area, l0, l1, l2;
        auto operator<=>(const Signature&) const = default;
    };
    const double modelScale = std::max(worldBoundingBox(assembly).diagonal(), 1e-30);
    std::map<Signature, std::vector<int>> buckets;
    std::vector<double> sizes(assembly.geometries.size());
    for (std::size_t g = 0; g < assembly.geometries.size(); ++g) {
        const gpu::TriangleMesh& mesh = assembly.geometries[g].mesh;
        Eigen::Vector3d centroid;
        Eigen::Matrix3d covariance;
        double area;
        gpu::surfaceMoments(mesh, centroid, covariance, area);
        const Eigen::Vector3d lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();
        // Rotation-invariant scale: the largest distance from the vertex centroid.
        const Eigen::Vector3d vertexMean = vertexCentroid(mesh);
        for (const Eigen::Vector3d& v : mesh.vertices)
            sizes[g] = std::max(sizes[g], (v - vertexMean).norm());
        const double unit = std::max(sizes[g], 1e-30);
        auto quantize = [](double x) { return (long long)std::llround(x * 1e4); };
        buckets[{mesh.vertices.size(), mesh.triangles.size(), quantize(area / (unit * unit)),
                 quantize(lambda[0] / (unit * unit)), quantize(lambda[1] / (unit * unit)),
                 quantize(lambda[2] / (unit * unit))}]
            .push_back(int(g));
    }

    // For each geometry: the geometry it equals (itself if none) and other = T(reference).
    std::vector<int> representative(assembly.geometries.size());
    std::vector<RigidTransform> toRepresentative(assembly.geometries.size());
    for (std::size_t g = 0; g < representative.size(); ++g)
        representative[g] = int(g);
    for (const auto& [signature, members] : buckets) {
        std::vector<int> references;
        for (int g : members) {
            // Float files round world coordinates: allow their precision at the part's position.
            double magnitude = 0;
            for (const Eigen::Vector3d& v : assembly.geometries[std::size_t(g)].mesh.vertices)
                magnitude = std::max(magnitude, v.cwiseAbs().maxCoeff());
            const double tolerance = std::max({1e-6 * sizes[std::size_t(g)], 1e-6 * magnitude, 1e-12 * modelScale});
            for (int r : references) {
                auto match = matchGeometry(assembly.geometries[std::size_t(r)].mesh,
                                           assembly.geometries[std::size_t(g)].mesh, tolerance);
                if (match) {
                    representative[std::size_t(g)] = r;
                    toRepresentative[std::size_t(g)] = *match;
                    break;
                }
            }
            if (representative[std::size_t(g)] == g)
                references.push_back(g);
        }
    }

    int redirected = 0;
    for (Part& part : assembly.parts) {
        const std::size_t g = std::size_t(part.geometry);
        if (representative[g] == int(g))
            continue;
        // world = P (T x_ref) = (R_P R_T) x_ref + (R_P t_T + t_P)
        const RigidTransform& t = toRepresentative[g];
        part.transform.translation = part.transform.rotation * t.translation + part.transform.translation;
        part.transform.rotation = part.transform.rotation * t.rotation;
        part.geometry = representative[g];
        ++redirected;
    }

    // Compact: keep geometries still referenced, in their original order.
    std::vector<int> newIndex(assembly.geometries.size(), -1);
    std::vector<Geometry> kept;
    for (const Part& part : assembly.parts)
        newIndex[std::size_t(part.geometry)] = 0;
    for (std::size_t g = 0; g < assembly.geometries.size(); ++g)
        if (newIndex[g] == 0) {
            newIndex[g] = int(kept.size());
            kept.push_back(std::move(assembly.geometries[g]));
        }
    assembly.geometries.swap(kept);
    for (Part& part : assembly.parts)
        part.geometry = newIndex[std::size_t(part.geometry)];
    return redirected;
}

}  // namespace unbolt::model
