// Weld, clean, orient and classify triangle meshes (see mesh_preparation.h).
#include "unbolt/gpu/mesh_preparation.h"

#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
    if (a > b)
        std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
}

struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
};

struct CellHash {
    std::size_t operator()(const CellKey& k) const
    {
        std::uint64_t h = std::uint64_t(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= std::uint64_t(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= std::uint64_t(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return std::size_t(h);
    }
};

// Merges vertices closer than `tolerance` into the first one seen; returns old → new indices.
std::vector<std::uint32_t> weldVertices(const std::vector<Eigen::Vector3d>& vertices, const std::vector<bool>& usable,
                                        double tolerance, std::vector<Eigen::Vector3d>& welded)
{
    std::vector<std::uint32_t> remap(vertices.size(), kNone);
    const double cell = tolerance > 0 ? tolerance : 1.0;
    std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> grid;
    grid.reserve(vertices.size());
    auto cellOf = [&](const Eigen::Vector3d& p) {
        return CellKey{std::int64_t(std::floor(p.x() / cell)), std::int64_t(std::floor(p.y() / cell)),
                       std::int64_t(std::floor(p.z() / cell))};
    };
    const double tolerance2 = tolerance * tolerance;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        if (!usable[i])
            continue;
        const Eigen::Vector3d& p = vertices[i];
        const CellKey c = cellOf(p);
        std::uint32_t found = kNone;
        for (std::int64_t dx = -1; dx <= 1 && found == kNone; ++dx)
            for (std::int64_t dy = -1; dy <= 1 && found == kNone; ++dy)
                for (std::int64_t dz = -1; dz <= 1 && found == kNone; ++dz) {
                    auto it = grid.find(CellKey{c.x + dx, c.y + dy, c.z + dz});
                    if (it == grid.end())
                        continue;
                    for (std::uint32_t candidate : it->second)
                        if ((welded[candidate] - p).squaredNorm() <= tolerance2) {
                            found = candidate;
                            break;
                        }
                }
        if (found == kNone) {
            found = std::uint32_t(welded.size());
            welded.push_back(p);
            grid[c].push_back(found);
        }
        remap[i] = found;
    }
    return remap;
}

// Removes collinear slivers (three distinct vertices, no area) by splitting the neighbour across
// the sliver's long edge at its middle vertex, so the surface stays watertight.
std::size_t splitNeedles(const std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles,
                         std::vector<bool>& needle)
{
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edgeTriangles;
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            edgeTriangles[edgeKey(triangles[t][k], triangles[t][(k + 1) % 3])].push_back(t);
    auto forget = [&](std::uint32_t t) {
        for (int k = 0; k < 3; ++k) {
            auto& list = edgeTriangles[edgeKey(triangles[t][k], triangles[t][(k + 1) % 3])];
            list.erase(std::remove(list.begin(), list.end(), t), list.end());
        }
    };
    auto remember = [&](std::uint32_t t) {
        for (int k = 0; k < 3; ++k)
            edgeTriangles[edgeKey(triangles[t][k], triangles[t][(k + 1) % 3])].push_back(t);
    };

    std::size_t split = 0;
    for (std::uint32_t t = 0; t < needle.size(); ++t) {
        if (!needle[t])
            continue;
        const Triangle tri = triangles[t];
        // The middle vertex is the one opposite the longest edge.
        int longest = 0;
        double longestLength = -1;
        for (int k = 0; k < 3; ++k) {
            const double length = (vertices[tri[(k + 1) % 3]] - vertices[tri[k]]).squaredNorm();
            if (length > longestLength) {
                longestLength = length;
                longest = k;
            }
        }
        const std::uint32_t a = tri[longest], c = tri[(longest + 1) % 3], b = tri[(longest + 2) % 3];
        forget(t);
        const std::vector<std::uint32_t> across = edgeTriangles[edgeKey(a, c)];
        if (across.size() == 1 && !needle[across[0]]) {
            const std::uint32_t n = across[0];
            const Triangle neighbour = triangles[n];
            int k = 0;
            while (!((neighbour[k] == a || neighbour[k] == c) &&
                     (neighbour[(k + 1) % 3] == a || neighbour[(k + 1) % 3] == c)))
                ++k;
            const std::uint32_t p = neighbour[k], q = neighbour[(k + 1) % 3], x = neighbour[(k + 2) % 3];
            forget(n);
            triangles[n] = {p, b, x};
            remember(n);
            triangles.push_back({b, q, x});
            needle.push_back(false);
            remember(std::uint32_t(triangles.size() - 1));
            ++split;
        }
    }
    return split;
}

struct EdgeUse {
    std::uint64_t key;
    std::uint32_t triangle;
    bool forward;  // traversed from the smaller to the larger vertex index
};

// A fixed direction along no axis or diagonal, for parity rays.
Eigen::Vector3d parityDirection()
{
    return Eigen::Vector3d(0.5773502691896257, 0.5773502691896258, 0.5773502691896259)
        .cross(Eigen::Vector3d(0.1234, -0.9876, 0.0321))
        .normalized();
}

// Ray parity from `point` along a fixed generic direction (Möller–Trumbore hits).
bool rayParityInside(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles,
                     const Eigen::Vector3d& point)
{
    const Eigen::Vector3d direction = parityDirection();
    int crossings = 0;
    for (const Triangle& t : triangles) {
        const Eigen::Vector3d& a = vertices[t[0]];
        const Eigen::Vector3d e1 = vertices[t[1]] - a;
        const Eigen::Vector3d e2 = vertices[t[2]] - a;
        const Eigen::Vector3d p = direction.cross(e2);
        const double det = e1.dot(p);
        if (det == 0)
            continue;
        const double inv = 1.0 / det;
        const Eigen::Vector3d s = point - a;
        const double u = s.dot(p) * inv;
        if (u < 0 || u > 1)
            continue;
        const Eigen::Vector3d q = s.cross(e1);
        const double v = direction.dot(q) * inv;
        if (v < 0 || u + v > 1)
            continue;
        if (e2.dot(q) * inv > 0)
            ++crossings;
    }
    return crossings % 2 == 1;
}

}  // namespace

bool isInsideClosedMesh(const TriangleMesh& mesh, const Eigen::Vector3d& point)
{
    return rayParityInside(mesh.vertices, mesh.triangles, point);
}

bool isInsideClosedMesh(const TriangleBvh& tree, const Eigen::Vector3d& point)
{
    int crossings = 0;
    tree.forEachRayHit(point, parityDirection(), [&](std::uint32_t) { ++crossings; });
    return crossings % 2 == 1;
}

PreparedMesh prepareMesh(const TriangleMesh& input, const MeshPreparationOptions& options)
{
    PreparedMesh result;
    MeshPreparationReport& report = result.report;
    report.inputVertices = input.vertices.size();
    report.inputTriangles = input.triangles.size();

    std::vector<bool> finite(input.vertices.size());
    BoundingBox box;
    for (std::size_t i = 0; i < input.vertices.size(); ++i) {
        finite[i] = input.vertices[i].allFinite();
        if (finite[i])
            box.extend(input.vertices[i]);
    }
    const double diagonal = box.diagonal();

    // Drop triangles that reference missing or non-finite vertices; weld only vertices in use.
    std::vector<bool> used(input.vertices.size(), false);
    std::vector<Triangle> triangles;
    triangles.reserve(input.triangles.size());
    for (const Triangle& t : input.triangles) {
        bool valid = true;
        for (std::uint32_t v : t)
            valid = valid && v < input.vertices.size() && finite[v];
        if (!valid) {
            ++report.nonFiniteTriangles;
            continue;
        }
        triangles.push_back(t);
        for (std::uint32_t v : t)
            used[v] = true;
    }

    TriangleMesh& mesh = result.mesh;
    const std::vector<std::uint32_t> remap =
        weldVertices(input.vertices, used, options.weldTolerance * diagonal, mesh.vertices);
    report.weldedVertices = std::size_t(std::count(used.begin(), used.end(), true)) - mesh.vertices.size();
    for (Triangle& t : triangles)
        for (std::uint32_t& v : t)
            v = remap[v];

    // Repeated vertices are dropped; distinct but collinear ones are split away.
    const double areaTolerance = options.degenerateAreaTolerance * diagonal * diagonal;
    std::vector<Triangle> kept;
    std::vector<bool> needle;
    kept.reserve(triangles.size());
    for (const Triangle& t : triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            ++report.degenerateTriangles;
            continue;
        }
        const double area =
            0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
        kept.push_back(t);
        needle.push_back(!(area > areaTolerance));
    }
    const std::size_t needles = std::size_t(std::count(needle.begin(), needle.end(), true));
    if (needles > 0) {
        report.splitNeedles = splitNeedles(mesh.vertices, kept, needle);
        report.degenerateTriangles += needles;
        std::vector<Triangle> withoutNeedles;
        withoutNeedles.reserve(kept.size());
        for (std::size_t t = 0; t < kept.size(); ++t)
            if (!needle[t])
                withoutNeedles.push_back(kept[t]);
        kept.swap(withoutNeedles);
    }

    // Exact duplicates (same three vertices, either orientation): keep the first.
    {
        std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>> sorted(kept.size());
        for (std::uint32_t t = 0; t < kept.size(); ++t) {
            std::array<std::uint32_t, 3> s = kept[t];
            std::sort(s.begin(), s.end());
            sorted[t] = {s, t};
        }
        std::sort(sorted.begin(), sorted.end());
        std::vector<bool> duplicate(kept.size(), false);
        for (std::size_t i = 1; i < sorted.size(); ++i)
            if (sorted[i].first == sorted[i - 1].first)
                duplicate[sorted[i].second] = true;
        std::vector<Triangle> unique;
        unique.reserve(kept.size());
        for (std::size_t t = 0; t < kept.size(); ++t)
            if (duplicate[t])
                ++report.duplicateTriangles;
            else
                unique.push_back(kept[t]);
        kept.swap(unique);
    }

    // Edge uses, grouped by undirected edge.
    const std::size_t n = kept.size();
    std::vector<EdgeUse> uses;
    uses.reserve(3 * n);
    for (std::uint32_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = kept[t][k], b = kept[t][(k + 1) % 3];
            uses.push_back({edgeKey(a, b), t, a < b});
        }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
        return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
    });

    // Manifold edges link triangles; `sameDirection` means one of the two must be reversed.
    struct Link {
        std::uint32_t other;
        bool sameDirection;
    };
    std::vector<std::vector<Link>> links(n);
    std::vector<bool> touchesBadEdge(n, false);
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].key == uses[i].key)
            ++j;
        const std::size_t count = j - i;
        if (count == 1) {
            ++report.boundaryEdges;
            touchesBadEdge[uses[i].triangle] = true;
        } else if (count == 2) {
            const bool same = uses[i].forward == uses[i + 1].forward;
            links[uses[i].triangle].push_back({uses[i + 1].triangle, same});
            links[uses[i + 1].triangle].push_back({uses[i].triangle, same});
        } else {
            ++report.nonManifoldEdges;
            for (std::size_t k = i; k < j; ++k)
                touchesBadEdge[uses[k].triangle] = true;
        }
        i = j;
    }

    // Propagate a consistent orientation over each shell (breadth first from its first triangle).
    std::vector<std::uint32_t> shellOf(n, kNone);
    std::vector<char> flip(n, 0);
    std::vector<std::vector<std::uint32_t>> shells;
    std::vector<bool> shellClosed;
    for (std::uint32_t seed = 0; seed < n; ++seed) {
        if (shellOf[seed] != kNone)
            continue;
        const std::uint32_t id = std::uint32_t(shells.size());
        shells.emplace_back();
        std::vector<std::uint32_t>& members = shells.back();
        bool orientable = true, closed = true;
        shellOf[seed] = id;
        members.push_back(seed);
        for (std::size_t head = 0; head < members.size(); ++head) {
            const std::uint32_t t = members[head];
            closed = closed && !touchesBadEdge[t];
            for (const Link& link : links[t]) {
                const char wanted = char(flip[t] ^ (link.sameDirection ? 1 : 0));
                if (shellOf[link.other] == kNone) {
                    shellOf[link.other] = id;
                    flip[link.other] = wanted;
                    members.push_back(link.other);
                } else if (flip[link.other] != wanted) {
                    orientable = false;
                }
            }
        }
        if (!orientable)
            ++report.nonOrientableShells;
        shellClosed.push_back(closed && orientable);
    }
    report.shells = shells.size();

    auto orientedTriangle = [&](std::uint32_t t) {
        Triangle tri = kept[t];
        if (flip[t])
            std::swap(tri[1], tri[2]);
        return tri;
    };

    // Closed shells face outward, cavities (inside an odd number of other shells) inward. Open
    // shells keep the orientation most of their triangles had in the file.
    std::vector<std::vector<Triangle>> shellTriangles(shells.size());
    for (std::size_t s = 0; s < shells.size(); ++s)
        for (std::uint32_t t : shells[s])
            shellTriangles[s].push_back(orientedTriangle(t));
    // Nesting depth of each closed shell: a parity ray from a point of the shell, through a BVH
    // of all closed shells' triangles, crosses each enclosing shell an odd number of times.
    std::vector<int> nestingDepth(shells.size(), 0);
    {
        TriangleMesh closedSurface{mesh.vertices, {}};
        std::vector<std::uint32_t> shellOfTriangle;
        for (std::size_t s = 0; s < shells.size(); ++s)
            if (shellClosed[s])
                for (const Triangle& t : shellTriangles[s]) {
                    closedSurface.triangles.push_back(t);
                    shellOfTriangle.push_back(std::uint32_t(s));
                }
        const std::size_t closedShells = std::size_t(std::count(shellClosed.begin(), shellClosed.end(), true));
        if (closedShells > 1) {
            const TriangleBvh bvh(closedSurface);
            const Eigen::Vector3d direction = parityDirection();
            std::vector<int> crossings(shells.size(), 0);
            std::vector<std::uint32_t> touched;
            for (std::size_t s = 0; s < shells.size(); ++s) {
                if (!shellClosed[s])
                    continue;
                const Triangle& probeTriangle = shellTriangles[s].front();
                const Eigen::Vector3d probe = (mesh.vertices[probeTriangle[0]] + mesh.vertices[probeTriangle[1]] +
                                               mesh.vertices[probeTriangle[2]]) /
                                              3.0;
                bvh.forEachRayHit(probe, direction, [&](std::uint32_t t) {
                    const std::uint32_t o = shellOfTriangle[t];
                    if (o == s)
                        return;
                    if (crossings[o]++ == 0)
                        touched.push_back(o);
                });
                for (std::uint32_t o : touched) {
                    nestingDepth[s] += crossings[o] % 2;
                    crossings[o] = 0;
                }
                touched.clear();
            }
        }
    }
    for (std::size_t s = 0; s < shells.size(); ++s) {
        bool reverse = false;
        if (shellClosed[s]) {
            double volume = 0;
            for (const Triangle& t : shellTriangles[s])
                volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
            const int depth = nestingDepth[s];
            const bool wantPositive = depth % 2 == 0;
            reverse = (volume > 0) != wantPositive;
        } else {
            std::size_t flipped = 0;
            for (std::uint32_t t : shells[s])
                flipped += flip[t] ? 1 : 0;
            reverse = 2 * flipped > shells[s].size();
        }
        if (reverse)
            for (std::uint32_t t : shells[s])
                flip[t] = char(!flip[t]);
    }

    mesh.triangles.reserve(n);
    for (std::uint32_t t = 0; t < n; ++t) {
        mesh.triangles.push_back(orientedTriangle(t));
        report.flippedTriangles += flip[t] ? 1 : 0;
    }
    report.closed =
        n > 0 && report.boundaryEdges == 0 && report.nonManifoldEdges == 0 && report.nonOrientableShells == 0;

    // Drop vertices no triangle uses any more.
    std::vector<std::uint32_t> compact(mesh.vertices.size(), kNone);
    std::vector<Eigen::Vector3d> usedVertices;
    for (Triangle& t : mesh.triangles)
        for (std::uint32_t& v : t) {
            if (compact[v] == kNone) {
                compact[v] = std::uint32_t(usedVertices.size());
                usedVertices.push_back(mesh.vertices[v]);
            }
            v = compact[v];
        }
    mesh.vertices.swap(usedVertices);
    return result;
}

}  // namespace unbolt::gpu

namespace unbolt::gpu {

bool isClosedManifold(const TriangleMesh& mesh)
{
    if (mesh.triangles.empty())
        return false;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> directed;
    directed.reserve(3 * mesh.triangles.size());
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            directed.emplace_back(t[k], t[(k + 1) % 3]);
    std::sort(directed.begin(), directed.end());
    if (std::adjacent_find(directed.begin(), directed.end()) != directed.end())
        return false;  // an edge used twice in the same direction
    for (const auto& [a, b] : directed)
        if (!std::binary_search(directed.begin(), directed.end(), std::make_pair(b, a)))
            return false;
    return true;
}

}  // namespace unbolt::gpu
