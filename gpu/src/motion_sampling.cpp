// On-demand sampling of fused groups and cascaded paths (see motion_sampling.h).
#include "unbolt/gpu/motion_sampling.h"

#include "pair_sampling.h"
#include "unbolt/gpu/primitive_bvh.h"

#include <algorithm>
#include <future>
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

// What (moving, blocker) is sampled with: its own frame, and the sphere and BVH of the pair it
// shares them with (itself without `shared`).
struct SampledObstacle {
    PairFrame frame;
    Sphere sphere;
    std::pair<std::uint32_t, std::uint32_t> source;

    std::shared_ptr<const PrimitiveBvh> bvh(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
                                            const PrimitiveOptions& options, SharedPairBvhs* shared) const
    {
        if (shared)
            return shared->bvh(source);
        return std::make_shared<const PrimitiveBvh>(pairBvh(scene, geometries, source.first, source.second, options));
    }
};

// Empty when `mayMeet`, asked of a sphere that holds the pair's obstacle, says nothing can
// meet it. With `shared`, the representative's obstacle lies within the tolerance of the
// pair's own (‖ΔK‖·|c_B| ≤ ‖ΔK‖_F·radius(G_B)), so the pair's sphere widened by twice the
// tolerance is asked first and the representative looked up only when that passes.
template <typename MayMeet>
std::optional<SampledObstacle> sampledObstacle(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
                                               std::uint32_t moving, std::uint32_t blocker, SharedPairBvhs* shared,
                                               MayMeet mayMeet)
{
    const PairObstacle own = pairObstacle(scene, geometries, moving, blocker);
    SampledObstacle sampled{own.frame, own.sphere, {moving, blocker}};
    if (shared) {
        const Sphere widened{own.sphere.centre, own.sphere.radius + 2 * shared->tolerance()};
        if (!mayMeet(widened, own.frame))
            return std::nullopt;
        sampled.source = shared->representative(moving, blocker);
        if (sampled.source != std::pair{moving, blocker})
            sampled.sphere = pairObstacle(scene, geometries, sampled.source.first, sampled.source.second).sphere;
    }
    if (!mayMeet(sampled.sphere, own.frame))
        return std::nullopt;
    return sampled;
}

std::size_t bytesOf(const PrimitiveBvh& bvh)
{
    return sizeof(PrimitiveBvh) + bvh.primitives().size() * sizeof(PackedPrimitive) +
           bvh.nodes().size() * sizeof(PrimitiveBvhNode);
}

}  // namespace

SharedPairBvhs::SharedPairBvhs(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
                               PrimitiveOptions options, double tolerance, std::size_t byteLimit)
    : m_scene(&scene), m_geometries(&geometries), m_options(options), m_tolerance(tolerance), m_byteLimit(byteLimit),
      m_partsOfGeometry(scene.geometries.size()), m_radii(scene.geometries.size())
{
    for (std::uint32_t p = 0; p < scene.parts.size(); ++p)
        m_partsOfGeometry[scene.parts[p].geometry].push_back(p);
    for (std::size_t g = 0; g < m_radii.size(); ++g)
        m_radii[g] = radiusAboutOrigin(scene.geometries[g]);
}

SharedPairBvhs::~SharedPairBvhs() = default;

std::pair<std::uint32_t, std::uint32_t> SharedPairBvhs::representative(std::uint32_t moving,
                                                                       std::uint32_t blocker) const
{
    const ScenePart& m = m_scene->parts[moving];
    const ScenePart& b = m_scene->parts[blocker];
    if (!(m_tolerance > 0))
        return {moving, blocker};
    const Eigen::Matrix3d k = m.rotation.transpose() * b.rotation;
    const double radius = m_radii[b.geometry];
    for (std::uint32_t a : m_partsOfGeometry[m.geometry]) {
        if (a > moving)
            break;
        const Eigen::Matrix3d toA = m_scene->parts[a].rotation.transpose();
        for (std::uint32_t c : m_partsOfGeometry[b.geometry]) {
            if (a == moving && c >= blocker)
                break;
            if (c != a && (toA * m_scene->parts[c].rotation - k).norm() * radius <= m_tolerance)
                return {a, c};
        }
    }
    return {moving, blocker};
}

std::shared_ptr<const PrimitiveBvh> SharedPairBvhs::bvh(PairKey key)
{
    std::promise<std::shared_ptr<const PrimitiveBvh>> promise;
    {
        std::unique_lock lock(m_mutex);
        if (auto it = m_bvhs.find(key); it != m_bvhs.end()) {
            ++m_reused;
            const auto pending = it->second;
            lock.unlock();  // another worker may still be building it
            return pending.get();
        }
        m_bvhs.emplace(key, promise.get_future().share());
        ++m_built;
    }
    std::shared_ptr<const PrimitiveBvh> bvh;
    try {
        bvh = std::make_shared<const PrimitiveBvh>(pairBvh(*m_scene, *m_geometries, key.first, key.second, m_options));
    } catch (...) {
        promise.set_exception(std::current_exception());
        const std::lock_guard lock(m_mutex);
        m_bvhs.erase(key);
        throw;
    }
    promise.set_value(bvh);
    const std::lock_guard lock(m_mutex);
    m_age.push_back(key);
    m_bytes += bytesOf(*bvh);
    // The oldest finished ones go first (only finished ones are in m_age).
    while (m_bytes > m_byteLimit && !m_age.empty()) {
        auto oldest = m_bvhs.find(m_age.front());
        m_bytes -= bytesOf(*oldest->second.get());
        m_bvhs.erase(oldest);
        m_age.pop_front();
    }
    return bvh;
}

std::size_t SharedPairBvhs::built() const
{
    const std::lock_guard lock(m_mutex);
    return m_built;
}

std::size_t SharedPairBvhs::reused() const
{
    const std::lock_guard lock(m_mutex);
    return m_reused;
}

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
                        const PrimitiveOptions& options, ThreadPool* pool, SharedPairBvhs* shared)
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
            const auto obstacle =
                sampledObstacle(scene, geometries, m, b, shared, [&](const Sphere& sphere, const PairFrame& frame) {
                    return motionCandidates(sphere, frame, layout, unit.axes);
                });
            if (!obstacle)
                continue;
            const std::shared_ptr<const PrimitiveBvh> bvh = obstacle->bvh(scene, geometries, options, shared);
            results[i].emplace(layout);
            sampleMotions(*bvh, &obstacle->sphere, obstacle->frame, layout, unit.axes, *results[i]);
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

std::vector<std::vector<std::uint32_t>> pathBlockers(const Scene& scene,
                                                     const std::vector<PreparedGeometry>& geometries,
                                                     std::span<const std::uint32_t> members,
                                                     std::span<const PathSegment> path,
                                                     const std::vector<char>& present, const PrimitiveOptions& options,
                                                     ThreadPool* pool, SharedPairBvhs* shared)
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
            hits[i].assign(path.size(), 0);
            auto segmentMeets = [&](const Sphere& sphere, const PairFrame& frame, std::size_t j) {
                return path[j].length > 0 && rayMeetsSphere(sphere, frame.origin + frame.toEntry * starts[j],
                                                            frame.toEntry * directions[j], path[j].length);
            };
            const auto obstacle =
                sampledObstacle(scene, geometries, m, b, shared, [&](const Sphere& sphere, const PairFrame& frame) {
                    for (std::size_t j = 0; j < path.size(); ++j)
                        if (segmentMeets(sphere, frame, j))
                            return true;
                    return false;
                });
            if (!obstacle)
                continue;
            std::shared_ptr<const PrimitiveBvh> bvh;
            for (std::size_t j = 0; j < path.size(); ++j) {
                if (!segmentMeets(obstacle->sphere, obstacle->frame, j))
                    continue;
                const Eigen::Vector3d origin = obstacle->frame.origin + obstacle->frame.toEntry * starts[j];
                const Eigen::Vector3d d = obstacle->frame.toEntry * directions[j];
                if (!bvh)
                    bvh = obstacle->bvh(scene, geometries, options, shared);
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
