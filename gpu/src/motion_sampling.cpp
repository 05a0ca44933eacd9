// On-demand sampling of fused groups and cascaded paths (see motion_sampling.h).
#include "unbolt/gpu/motion_sampling.h"

#include "pair_sampling.h"
#include "unbolt/gpu/primitive_bvh.h"

#include <algorithm>
#include <optional>

namespace unbolt::gpu {
namespace {

// Every (member, other) pair the unit is tested on, member-major.
std::vector<std::pair<std::uint32_t, std::uint32_t>>
unitPairs(const Scene& scene, std::span<const std::uint32_t> members, const std::vector<char>& present)
{
    std::vector<char> member(scene.parts.size(), 0);
    for (std::uint32_t m : members)
        member[m] = 1;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<std::uint32_t> sorted(members.begin(), members.end());
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (std::uint32_t m : sorted)
        for (std::uint32_t b = 0; b < scene.parts.size(); ++b)
            if (!member[b] && (present.empty() || present[b]))
                pairs.emplace_back(m, b);
    return pairs;
}

struct PairObstacle {
    PairFrame frame;
    Sphere sphere;
};

// The obstacle of `moving` against `blocker` built for this pair alone (no catalog).
PairObstacle pairObstacle(const Scene& scene, const std::vector<PreparedGeometry>& geometries, std::uint32_t moving,
                          std::uint32_t blocker)
{
    const ScenePart& m = scene.parts[moving];
    const ScenePart& b = scene.parts[blocker];
    const Eigen::Matrix3d k = m.rotation.transpose() * b.rotation;
    return {pairFrame(scene, moving, blocker), obstacleSphere(geometries[m.geometry], geometries[b.geometry], k)};
}

PrimitiveBvh pairBvh(const Scene& scene, const std::vector<PreparedGeometry>& geometries, std::uint32_t moving,
                     std::uint32_t blocker, const PrimitiveOptions& options)
{
    const ScenePart& m = scene.parts[moving];
    const ScenePart& b = scene.parts[blocker];
    const Eigen::Matrix3d k = m.rotation.transpose() * b.rotation;
    return PrimitiveBvh(generatePrimitives(geometries[m.geometry], geometries[b.geometry], k, options).primitives);
}

}  // namespace

MotionAxes unitAxes(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
                    std::span<const std::uint32_t> members)
{
    if (members.size() == 1) {
        const ScenePart& p = scene.parts[members[0]];
        const PrincipalFrame& frame = geometries[p.geometry].frame;
        return {p.rotation * frame.axes, frame.extent()};
    }
    TriangleMesh world;
    for (std::uint32_t m : members) {
        const ScenePart& p = scene.parts[m];
        const TriangleMesh& mesh = scene.geometries[p.geometry];
        const std::uint32_t base = std::uint32_t(world.vertices.size());
        for (const Eigen::Vector3d& v : mesh.vertices)
            world.vertices.push_back(p.toWorld(v));
        for (const Triangle& t : mesh.triangles)
            world.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    const PrincipalFrame frame = principalFrame(world);
    return {frame.axes, frame.extent()};
}

UnitBlocking sampleUnit(const Scene& scene, const std::vector<PreparedGeometry>& geometries, const MotionLayout& layout,
                        std::span<const std::uint32_t> members, const std::vector<char>& present,
                        const PrimitiveOptions& options, ThreadPool* pool)
{
    UnitBlocking unit;
    unit.records = DirectedRecords(layout.cone.sampleCount(), layout.dualSampleCount());
    unit.members.assign(members.begin(), members.end());
    unit.axes = unitAxes(scene, geometries, members);
    const auto pairs = unitPairs(scene, members, present);
    std::vector<std::optional<MotionMasks>> results(pairs.size());
    (pool ? *pool : ThreadPool::shared()).parallelFor(pairs.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const auto [m, b] = pairs[i];
            const PairObstacle obstacle = pairObstacle(scene, geometries, m, b);
            if (!motionCandidates(obstacle.sphere, obstacle.frame, layout, unit.axes))
                continue;
            const PrimitiveBvh bvh = pairBvh(scene, geometries, m, b, options);
            results[i].emplace(layout);
            sampleMotions(bvh, &obstacle.sphere, obstacle.frame, layout, unit.axes, *results[i]);
        }
    });
    // Merge member by member into one record per blocker, in blocker order.
    std::vector<std::optional<MotionMasks>> byBlocker(scene.parts.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        if (!results[i])
            continue;
        std::optional<MotionMasks>& target = byBlocker[pairs[i].second];
        if (target)
            target->merge(*results[i]);
        else
            target = std::move(results[i]);
    }
    for (std::uint32_t b = 0; b < byBlocker.size(); ++b)
        if (byBlocker[b]) {
            DirectedBlocking record = byBlocker[b]->compact(b);
            if (!record.empty())
                unit.records.append(record);
        }
    return unit;
}

std::vector<std::vector<std::uint32_t>>
pathBlockers(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
             std::span<const std::uint32_t> members, std::span<const PathSegment> path,
             const std::vector<char>& present, const PrimitiveOptions& options, ThreadPool* pool)
{
    // Segment starts as world displacements of the unit.
    std::vector<Eigen::Vector3d> starts(path.size(), Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> directions(path.size());
    for (std::size_t j = 0; j < path.size(); ++j) {
        directions[j] = path[j].direction.normalized();
        if (j + 1 < path.size())
            starts[j + 1] = starts[j] + path[j].length * directions[j];
    }
    const auto pairs = unitPairs(scene, members, present);
    std::vector<std::vector<char>> hits(pairs.size());
    (pool ? *pool : ThreadPool::shared()).parallelFor(pairs.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const auto [m, b] = pairs[i];
            const PairObstacle obstacle = pairObstacle(scene, geometries, m, b);
            std::optional<PrimitiveBvh> bvh;
            hits[i].assign(path.size(), 0);
            for (std::size_t j = 0; j < path.size(); ++j) {
                const Eigen::Vector3d origin = obstacle.frame.origin + obstacle.frame.toEntry * starts[j];
                const Eigen::Vector3d d = obstacle.frame.toEntry * directions[j];
                if (!(path[j].length > 0) || !rayMeetsSphere(obstacle.sphere, origin, d, path[j].length))
                    continue;
                if (!bvh)
                    bvh.emplace(pairBvh(scene, geometries, m, b, options));
                hits[i][j] = bvh->hitWithin(origin, d, path[j].length, Culling::All) ? 1 : 0;
            }
        }
    });
    std::vector<std::vector<std::uint32_t>> blockers(path.size());
    for (std::size_t i = 0; i < pairs.size(); ++i)
        for (std::size_t j = 0; j < path.size(); ++j)
            if (hits[i][j])
                blockers[j].push_back(pairs[i].second);
    for (std::vector<std::uint32_t>& list : blockers) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    return blockers;
}

}  // namespace unbolt::gpu
