// The recurring-constellation search (see recurrences.h).
#include "unbolt/model/recurrences.h"

#include "unbolt/model/geometry_identity.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string>

namespace unbolt::model {
namespace {

RigidTransform inverse(const RigidTransform& t)
{
    return {t.rotation.transpose(), -(t.rotation.transpose() * t.translation)};
}

RigidTransform compose(const RigidTransform& outer, const RigidTransform& inner)
{
    return {outer.rotation * inner.rotation, outer.rotation * inner.translation + outer.translation};
}

// What a placement is compared on: the corners of the geometry's local bounding box, its
// vertex centroid (which every symmetry keeps) and, found only when a frame needs them, the
// symmetries by which congruent parts' frames may differ (a file's detected instances of a
// square frame may be turned a quarter turn against each other).
struct GeometryShape {
    const gpu::TriangleMesh* mesh = nullptr;
    std::array<Eigen::Vector3d, 8> corners;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double allowed = 0;                                     // tolerance × diagonal
    std::optional<std::vector<RigidTransform>> symmetries;  // the identity first

    const std::vector<RigidTransform>& knownSymmetries()
    {
        if (!symmetries)
            symmetries = geometrySymmetries(*mesh, allowed);
        return *symmetries;
    }
};

// The shapes of the selected geometries (the others are never compared).
std::vector<GeometryShape> geometryShapes(const Assembly& assembly, const std::vector<std::uint32_t>& selection,
                                          double tolerance)
{
    std::vector<GeometryShape> shapes(assembly.geometries.size());
    for (std::uint32_t p : selection) {
        GeometryShape& shape = shapes[std::size_t(assembly.parts[p].geometry)];
        if (shape.mesh)
            continue;
        shape.mesh = &assembly.geometries[std::size_t(assembly.parts[p].geometry)].mesh;
        const std::vector<Eigen::Vector3d>& vertices = shape.mesh->vertices;
        Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
        if (!vertices.empty()) {
            lo = hi = vertices.front();
            for (const Eigen::Vector3d& v : vertices) {
                lo = lo.cwiseMin(v);
                hi = hi.cwiseMax(v);
                shape.centroid += v;
            }
            shape.centroid /= double(vertices.size());
        }
        for (int c = 0; c < 8; ++c)
            shape.corners[std::size_t(c)] = {c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z()};
        const double diagonal = (hi - lo).norm();
        shape.allowed = tolerance * (diagonal > 0 ? diagonal : 1.0);
    }
    return shapes;
}

bool sameFrame(const GeometryShape& shape, const RigidTransform& actual, const RigidTransform& expected)
{
    const Eigen::Matrix3d dr = actual.rotation - expected.rotation;
    const Eigen::Vector3d dt = actual.translation - expected.translation;
    const double allowed2 = shape.allowed * shape.allowed;
    for (const Eigen::Vector3d& corner : shape.corners)
        if ((dr * corner + dt).squaredNorm() > allowed2)
            return false;
    return true;
}

// The part stands where expected if its frame is the expected one up to a symmetry; the
// symmetries are only looked for where the centroids agree.
bool samePlacement(GeometryShape& shape, const RigidTransform& actual, const RigidTransform& expected)
{
    if (sameFrame(shape, actual, expected))
        return true;
    if ((actual.apply(shape.centroid) - expected.apply(shape.centroid)).norm() > shape.allowed)
        return false;
    const std::vector<RigidTransform>& symmetries = shape.knownSymmetries();
    return std::any_of(symmetries.begin() + 1, symmetries.end(), [&](const RigidTransform& symmetry) {
        return sameFrame(shape, actual, compose(expected, symmetry));
    });
}

// The selection as a pattern to grow: parts in breadth-first order from the anchor, each
// reached from an earlier one through a contact, with its placement relative to the anchor.
struct Pattern {
    std::vector<std::uint32_t> order;
    std::vector<int> parent;                     // position in `order`; −1 for the anchor
    std::vector<std::vector<int>> earlierEdges;  // other contacts to earlier positions
    std::vector<RigidTransform> relative;        // T_anchor⁻¹ · T_part
    std::vector<int> geometry;
};

Pattern selectionPattern(const Assembly& assembly, const gpu::ContactGraph& contacts,
                         const std::vector<std::uint32_t>& selection, std::uint32_t anchor)
{
    const std::size_t n = assembly.parts.size();
    std::vector<int> position(n, -1);
    std::vector<char> selected(n, 0);
    for (std::uint32_t p : selection)
        selected[p] = 1;
    Pattern pattern;
    pattern.order.push_back(anchor);
    pattern.parent.push_back(-1);
    position[anchor] = 0;
    for (std::size_t k = 0; k < pattern.order.size(); ++k)
        for (std::uint32_t q : contacts.neighbours[pattern.order[k]])
            if (selected[q] && position[q] < 0) {
                position[q] = int(pattern.order.size());
                pattern.order.push_back(q);
                pattern.parent.push_back(int(k));
            }
    if (pattern.order.size() != selection.size())
        throw RecurrenceError("the selection is not connected by contacts: select parts that touch each other");
    const RigidTransform toAnchor = inverse(assembly.parts[anchor].transform);
    pattern.earlierEdges.resize(pattern.order.size());
    for (std::size_t k = 0; k < pattern.order.size(); ++k) {
        const std::uint32_t p = pattern.order[k];
        for (std::uint32_t q : contacts.neighbours[p])
            if (selected[q] && position[q] < int(k) && position[q] != pattern.parent[k])
                pattern.earlierEdges[k].push_back(position[q]);
        pattern.relative.push_back(compose(toAnchor, assembly.parts[p].transform));
        pattern.geometry.push_back(assembly.parts[p].geometry);
    }
    return pattern;
}

// Grows one instance from a seed: position k is matched among the neighbours of the part that
// position parent[k] matched, backtracking when a later position finds no match. Placements
// leave almost no choice, so backtracking is rare; a bounded number of backtracks per seed
// keeps a pathological model (many coincident congruent parts) from taking forever.
constexpr std::size_t kBacktracksPerPosition = 64;

class InstanceSearch {
public:
    InstanceSearch(const Assembly& assembly, const gpu::ContactGraph& contacts, const Pattern& pattern,
                   std::vector<GeometryShape>& shapes, const std::vector<char>& used)
        : m_assembly(assembly), m_contacts(contacts), m_pattern(pattern), m_shapes(shapes), m_used(used),
          m_taken(assembly.parts.size(), 0), m_matched(pattern.order.size()), m_expected(pattern.order.size())
    {
    }

    // The parts matched to the pattern's positions, or empty when the seed grows no instance;
    // `anchorFrame` is then the seed's frame that stands for the anchor's (up to a symmetry).
    // The seed's own frame is tried first; its symmetric alternatives only when that fails.
    std::vector<std::uint32_t> grow(std::uint32_t seed, RigidTransform& anchorFrame)
    {
        if (growFrom(seed, anchorFrame = m_assembly.parts[seed].transform))
            return m_matched;
        const std::vector<RigidTransform>& symmetries = m_shapes[std::size_t(m_pattern.geometry[0])].knownSymmetries();
        for (std::size_t s = 1; s < symmetries.size(); ++s)
            if (growFrom(seed, anchorFrame = compose(m_assembly.parts[seed].transform, symmetries[s])))
                return m_matched;
        return {};
    }

private:
    bool growFrom(std::uint32_t seed, const RigidTransform& anchorFrame)
    {
        for (std::size_t k = 0; k < m_expected.size(); ++k)
            m_expected[k] = compose(anchorFrame, m_pattern.relative[k]);
        m_matched[0] = seed;
        m_taken[seed] = 1;
        m_budget = kBacktracksPerPosition * m_pattern.order.size();
        const bool found = match(1);
        for (std::uint32_t p : m_matched)
            m_taken[p] = 0;
        return found;
    }

    bool match(std::size_t k)
    {
        if (k == m_pattern.order.size())
            return true;
        const int geometry = m_pattern.geometry[k];
        for (std::uint32_t candidate : m_contacts.neighbours[m_matched[std::size_t(m_pattern.parent[k])]]) {
            const Part& part = m_assembly.parts[candidate];
            if (m_used[candidate] || m_taken[candidate] || part.geometry != geometry ||
                !samePlacement(m_shapes[std::size_t(geometry)], part.transform, m_expected[k]))
                continue;
            const bool edges =
                std::all_of(m_pattern.earlierEdges[k].begin(), m_pattern.earlierEdges[k].end(),
                            [&](int j) { return m_contacts.find(m_matched[std::size_t(j)], candidate) != nullptr; });
            if (!edges)
                continue;
            m_matched[k] = candidate;
            m_taken[candidate] = 1;
            if (match(k + 1))
                return true;
            m_taken[candidate] = 0;
            if (m_budget == 0)
                break;
            --m_budget;
        }
        m_matched[k] = 0;
        return false;
    }

    const Assembly& m_assembly;
    const gpu::ContactGraph& m_contacts;
    const Pattern& m_pattern;
    std::vector<GeometryShape>& m_shapes;
    const std::vector<char>& m_used;
    std::vector<char> m_taken;
    std::vector<std::uint32_t> m_matched;
    std::vector<RigidTransform> m_expected;
    std::size_t m_budget = 0;  // backtracks the seed may still take
};

}  // namespace

Recurrences findRecurrences(const Assembly& assembly, const gpu::ContactGraph& contacts,
                            std::span<const std::uint32_t> selection, double tolerance)
{
    const std::size_t n = assembly.parts.size();
    if (contacts.neighbours.size() != n)
        throw RecurrenceError("the contact graph does not belong to this assembly");
    Recurrences result;
    result.selection.assign(selection.begin(), selection.end());
    std::sort(result.selection.begin(), result.selection.end());
    result.selection.erase(std::unique(result.selection.begin(), result.selection.end()), result.selection.end());
    if (result.selection.empty())
        throw RecurrenceError("select at least one part to find its recurrences");
    if (result.selection.back() >= n)
        throw RecurrenceError("part " + std::to_string(result.selection.back()) + " is out of range (the model has " +
                              std::to_string(n) + " parts)");

    std::vector<std::vector<std::uint32_t>> byGeometry(assembly.geometries.size());
    for (std::uint32_t p = 0; p < n; ++p)
        byGeometry[std::size_t(assembly.parts[p].geometry)].push_back(p);
    // Seeds: the parts of the selected geometry with the fewest parts (then the fewest vertices,
    // so that its symmetries, if needed, are quick to find).
    const auto rarity = [&](std::uint32_t p) {
        const std::size_t g = std::size_t(assembly.parts[p].geometry);
        return std::make_pair(byGeometry[g].size(), assembly.geometries[g].mesh.vertices.size());
    };
    result.anchor = result.selection.front();
    for (std::uint32_t p : result.selection)
        if (rarity(p) < rarity(result.anchor))
            result.anchor = p;
    const Pattern pattern = selectionPattern(assembly, contacts, result.selection, result.anchor);
    std::vector<GeometryShape> shapes = geometryShapes(assembly, result.selection, tolerance);

    // Position k of the pattern is selection[column[k]].
    std::vector<std::size_t> column(pattern.order.size());
    for (std::size_t k = 0; k < pattern.order.size(); ++k)
        column[k] = std::size_t(std::lower_bound(result.selection.begin(), result.selection.end(), pattern.order[k]) -
                                result.selection.begin());
    const RigidTransform fromAnchor = inverse(assembly.parts[result.anchor].transform);
    std::vector<char> used(n, 0);
    auto accept = [&](const std::vector<std::uint32_t>& matched, const RigidTransform& anchorFrame) {
        Recurrence instance;
        instance.mapping.resize(matched.size());
        for (std::size_t k = 0; k < matched.size(); ++k) {
            instance.mapping[column[k]] = matched[k];
            used[matched[k]] = 1;
        }
        instance.parts = matched;
        std::sort(instance.parts.begin(), instance.parts.end());
        instance.motion = compose(anchorFrame, fromAnchor);
        result.instances.push_back(std::move(instance));
    };
    accept(pattern.order, assembly.parts[result.anchor].transform);
    result.instances.front().motion = {};  // exactly the identity for the selection itself

    InstanceSearch search(assembly, contacts, pattern, shapes, used);
    RigidTransform anchorFrame;
    for (std::uint32_t seed : byGeometry[std::size_t(assembly.parts[result.anchor].geometry)]) {
        if (used[seed])
            continue;
        const std::vector<std::uint32_t> matched = search.grow(seed, anchorFrame);
        if (!matched.empty())
            accept(matched, anchorFrame);
    }
    return result;
}

std::vector<std::uint32_t> mappedParts(const Recurrences& recurrences, const Recurrence& instance,
                                       std::span<const std::uint32_t> parts)
{
    std::vector<std::uint32_t> mapped;
    for (std::uint32_t p : parts) {
        const auto it = std::lower_bound(recurrences.selection.begin(), recurrences.selection.end(), p);
        if (it != recurrences.selection.end() && *it == p)
            mapped.push_back(instance.mapping[std::size_t(it - recurrences.selection.begin())]);
    }
    std::sort(mapped.begin(), mapped.end());
    return mapped;
}

}  // namespace unbolt::model
