// Contact detection between placed parts (see contact_graph.h).
#include "unbolt/gpu/contact_graph.h"

#include "unbolt/gpu/thread_pool.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <mutex>
#include <numeric>

namespace unbolt::gpu {
namespace {

// A plane distance this much (relative to the coordinates) beyond the distance asked about is
// beyond it for the exact tests too: their rounding is some ulps of the coordinates.
constexpr double kApartRounding = 1e-9;

// Candidate pairs whose δ-inflated world boxes overlap (sweep along x).
std::vector<std::pair<std::uint32_t, std::uint32_t>> overlappingBoxes(const std::vector<BoundingBox>& boxes,
                                                                      double delta)
{
    std::vector<std::uint32_t> order(boxes.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t x, std::uint32_t y) { return boxes[x].min.x() < boxes[y].min.x(); });
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const BoundingBox& a = boxes[order[i]];
        for (std::size_t j = i + 1; j < order.size(); ++j) {
            const BoundingBox& b = boxes[order[j]];
            if (b.min.x() > a.max.x() + delta)
                break;
            if ((a.min.array() <= b.max.array() + delta).all() && (b.min.array() <= a.max.array() + delta).all())
                pairs.emplace_back(std::min(order[i], order[j]), std::max(order[i], order[j]));
        }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

// Sample points of a triangle: vertices, edge midpoints, centroid and the inner midpoints.
std::array<Eigen::Vector3d, 10> samplePoints(const TriangleVertices& t)
{
    const Eigen::Vector3d c = (t.a + t.b + t.c) / 3.0;
    return {t.a,
            t.b,
            t.c,
            0.5 * (t.a + t.b),
            0.5 * (t.b + t.c),
            0.5 * (t.c + t.a),
            c,
            0.5 * (c + t.a),
            0.5 * (c + t.b),
            0.5 * (c + t.c)};
}

// How far the vertices of `other` all lie on one side of the plane of `t` (≤ 0: on both sides;
// NaN for a degenerate t).
double beyondPlaneOf(const TriangleVertices& t, const TriangleVertices& other)
{
    const Eigen::Vector3d n = (t.b - t.a).cross(t.c - t.a).normalized();
    const double a = n.dot(other.a - t.a), b = n.dot(other.b - t.a), c = n.dot(other.c - t.a);
    return std::max(std::min({a, b, c}), -std::max({a, b, c}));
}

struct SideResult {
    double distance = std::numeric_limits<double>::infinity();
    double area = 0;
    std::vector<Eigen::Vector3d> normals;  // of the other part, in the other part's local frame
};

// Looks at `mover`'s triangles against `other`'s BVH, everything in other's local frame.
SideResult examineSide(const TriangleMesh& mover, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                       const TriangleBvh& other, double delta, const ContactOptions& options)
{
    SideResult side;
    for (const Triangle& tri : mover.triangles) {
        const TriangleVertices t{rotation * mover.vertices[tri[0]] + translation,
                                 rotation * mover.vertices[tri[1]] + translation,
                                 rotation * mover.vertices[tri[2]] + translation};
        BoundingBox box;
        box.extend(t.a);
        box.extend(t.b);
        box.extend(t.c);
        box.min.array() -= delta;
        box.max.array() += delta;
        const Eigen::Vector3d normal = (t.b - t.a).cross(t.c - t.a).normalized();
        bool touching = false;
        other.forEachOverlapping(box, [&](std::uint32_t o) {
            const TriangleVertices u = other.triangle(o);
            // Only distances up to δ count (the side's distance matters only where it is ≤ δ), and
            // triangles apart across a plane cannot intersect.
            const double gap = planeGap(t, u);
            if (gap > delta)
                return;
            Eigen::Vector3d p, q;
            const double d = gap > 0 ? disjointTriangleDistance(t, u, p, q) : triangleDistance(t, u, p, q);
            side.distance = std::min(side.distance, d);
            if (d > delta)
                return;
            const Eigen::Vector3d otherNormal = (u.b - u.a).cross(u.c - u.a).normalized();
            if (normal.dot(otherNormal) > options.facingCosine)
                return;
            touching = true;
            side.normals.push_back(otherNormal);
        });
        if (!touching)
            continue;
        int close = 0;
        const auto points = samplePoints(t);
        for (const Eigen::Vector3d& p : points)
            close += other.distanceTo(p) <= delta ? 1 : 0;
        side.area += 0.5 * (t.b - t.a).cross(t.c - t.a).norm() * double(close) / double(points.size());
    }
    return side;
}

std::vector<Eigen::Vector3d> clusterNormals(const std::vector<Eigen::Vector3d>& normals, double angle)
{
    const double cosine = std::cos(angle);
    std::vector<Eigen::Vector3d> sums, clusters;
    for (const Eigen::Vector3d& n : normals) {
        bool merged = false;
        for (std::size_t c = 0; c < clusters.size() && !merged; ++c)
            if (clusters[c].dot(n) >= cosine) {
                sums[c] += n;
                clusters[c] = sums[c].normalized();
                merged = true;
            }
        if (!merged) {
            sums.push_back(n);
            clusters.push_back(n);
        }
    }
    return clusters;
}

}  // namespace

const Contact* ContactGraph::find(std::uint32_t a, std::uint32_t b) const
{
    if (a > b)
        std::swap(a, b);
    auto it = std::lower_bound(contacts.begin(), contacts.end(), std::make_pair(a, b),
                               [](const Contact& c, const std::pair<std::uint32_t, std::uint32_t>& key) {
                                   return std::make_pair(c.a, c.b) < key;
                               });
    return it != contacts.end() && it->a == a && it->b == b ? &*it : nullptr;
}

bool ContactGraph::locallyBlocks(std::uint32_t moving, std::uint32_t blocker, const Eigen::Vector3d& d,
                                 double tolerance) const
{
    const Contact* contact = find(moving, blocker);
    if (!contact)
        return false;
    const double sign = moving == contact->a ? 1.0 : -1.0;
    for (const Eigen::Vector3d& n : contact->normals)
        if (sign * d.dot(n) < -tolerance)
            return true;
    return false;
}

double defaultContactDelta(double epsilon, double assemblyDiagonal)
{
    return 2 * epsilon + 1e-4 * assemblyDiagonal;
}

double planeGap(const TriangleVertices& s, const TriangleVertices& t)
{
    double scale = 0;
    for (const Eigen::Vector3d* v : {&s.a, &s.b, &s.c, &t.a, &t.b, &t.c})
        scale = std::max(scale, v->cwiseAbs().maxCoeff());
    double gap = -std::numeric_limits<double>::infinity();
    for (const double across : {beyondPlaneOf(s, t), beyondPlaneOf(t, s)})
        if (across > gap)  // false for NaN
            gap = across;
    return gap - kApartRounding * scale;
}

bool fartherApartThan(const TriangleVertices& s, const TriangleVertices& t, double distance)
{
    return planeGap(s, t) > distance;
}

double pairDelta(const Scene& scene, const ContactOptions& options, std::uint32_t a, std::uint32_t b)
{
    return options.delta + scene.alreadyErodedBy(scene.parts[a].geometry) +
           scene.alreadyErodedBy(scene.parts[b].geometry);
}

ContactGraph buildContactGraph(const Scene& scene, const ContactOptions& options, TaskControl* control)
{
    ContactGraph graph;
    graph.partCount = scene.parts.size();
    graph.neighbours.resize(scene.parts.size());
    std::vector<BoundingBox> boxes(scene.parts.size());
    for (std::size_t p = 0; p < scene.parts.size(); ++p)
        boxes[p] = worldBoundingBox(scene, p);
    double largestErosion = 0;
    for (std::size_t g = 0; g < scene.geometries.size(); ++g)
        largestErosion = std::max(largestErosion, scene.alreadyErodedBy(g));
    const auto candidates = overlappingBoxes(boxes, options.delta + 2 * largestErosion);
    std::vector<TriangleBvh> trees;
    trees.reserve(scene.geometries.size());
    for (const TriangleMesh& mesh : scene.geometries)
        trees.emplace_back(mesh);

    std::vector<Contact> found(candidates.size());
    std::vector<char> inContact(candidates.size(), 0);
    ThreadPool::shared().parallelFor(
        candidates.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                const auto [a, b] = candidates[i];
                const ScenePart& pa = scene.parts[a];
                const ScenePart& pb = scene.parts[b];
                // a's triangles in b's frame, then b's triangles in a's frame.
                const Eigen::Matrix3d aInB = pb.rotation.transpose() * pa.rotation;
                const Eigen::Vector3d aInBt = pb.rotation.transpose() * (pa.translation - pb.translation);
                const double delta = pairDelta(scene, options, a, b);
                const SideResult fromA =
                    examineSide(scene.geometries[pa.geometry], aInB, aInBt, trees[pb.geometry], delta, options);
                if (fromA.distance > delta)
                    continue;
                const Eigen::Matrix3d bInA = aInB.transpose();
                const Eigen::Vector3d bInAt = -(bInA * aInBt);
                const SideResult fromB =
                    examineSide(scene.geometries[pb.geometry], bInA, bInAt, trees[pa.geometry], delta, options);
                std::vector<Eigen::Vector3d> normals;
                for (const Eigen::Vector3d& n : fromA.normals)
                    normals.push_back(pb.rotation * n);  // b's outward normals
                for (const Eigen::Vector3d& n : fromB.normals)
                    normals.push_back(-(pa.rotation * n));  // opposite of a's outward normals
                Contact& contact = found[i];
                contact.a = a;
                contact.b = b;
                contact.distance = std::min(fromA.distance, fromB.distance);
                contact.area = std::max(fromA.area, fromB.area);  // each side underestimates big triangles
                contact.normals = clusterNormals(normals, options.normalClusterAngle);
                inContact[i] = 1;
            }
            if (control)
                control->report(double(end) / double(candidates.size()), "contacts");
        },
        8, control);
    for (std::size_t i = 0; i < candidates.size(); ++i)
        if (inContact[i]) {
            graph.neighbours[found[i].a].push_back(found[i].b);
            graph.neighbours[found[i].b].push_back(found[i].a);
            graph.contacts.push_back(std::move(found[i]));
        }
    return graph;
}

std::vector<std::uint32_t> localBlockers(const ContactGraph& graph, std::span<const std::uint32_t> members,
                                         const Eigen::Vector3d& d, const std::vector<char>& present)
{
    std::vector<std::uint32_t> blockers;
    for (std::uint32_t m : members)
        for (std::uint32_t b : graph.neighbours[m])
            if ((present.empty() || present[b]) && std::find(members.begin(), members.end(), b) == members.end() &&
                graph.locallyBlocks(m, b, d))
                blockers.push_back(b);
    std::sort(blockers.begin(), blockers.end());
    blockers.erase(std::unique(blockers.begin(), blockers.end()), blockers.end());
    return blockers;
}

}  // namespace unbolt::gpu
