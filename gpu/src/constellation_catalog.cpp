// Building the constellation catalog (see constellation_catalog.h).
#include "unbolt/gpu/constellation_catalog.h"

#include "unbolt/gpu/thread_pool.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kReversedBit = 0x80000000u;

// Relative rotations are bucketed by their quaternion on a grid; a miss in a pair's own cell
// searches the 3⁴ neighbours (and the antipodal quaternion's), so matches within tolerance
// are never lost at a cell boundary.
struct CellKey {
    std::uint32_t geometryA, geometryB;
    std::array<std::int64_t, 4> cell;
    bool operator==(const CellKey&) const = default;
};
struct CellKeyHash {
    std::size_t operator()(const CellKey& k) const
    {
        std::uint64_t h = (std::uint64_t(k.geometryA) << 32) ^ k.geometryB;
        for (std::int64_t c : k.cell)
            h = (h ^ std::uint64_t(c)) * 0x100000001B3ull + (h >> 29);
        return std::size_t(h);
    }
};

class EntryIndex {
public:
    EntryIndex(const std::vector<CatalogEntry>& entries, const std::vector<double>& radii, double tolerance)
        : m_entries(entries), m_radii(radii), m_tolerance(tolerance)
    {
    }

    // The entry for (geometryA, geometryB, k), or -1.
    long find(std::uint32_t geometryA, std::uint32_t geometryB, const Eigen::Matrix3d& k) const
    {
        const Eigen::Vector4d q = quaternion(k);
        const double h = cellSize(geometryB);
        for (const Eigen::Vector4d& candidate : {q, Eigen::Vector4d(-q)}) {
            const CellKey key = keyOf(geometryA, geometryB, candidate, h);
            if (long e = searchCell(key, k); e >= 0)
                return e;
        }
        for (const Eigen::Vector4d& candidate : {q, Eigen::Vector4d(-q)}) {
            const CellKey centre = keyOf(geometryA, geometryB, candidate, h);
            for (int n = 0; n < 81; ++n) {
                CellKey key = centre;
                int code = n;
                for (int i = 0; i < 4; ++i, code /= 3)
                    key.cell[std::size_t(i)] += code % 3 - 1;
                if (long e = searchCell(key, k); e >= 0)
                    return e;
            }
        }
        return -1;
    }

    void insert(std::uint32_t entry)
    {
        const CatalogEntry& e = m_entries[entry];
        m_cells[keyOf(e.geometryA, e.geometryB, quaternion(e.relativeRotation), cellSize(e.geometryB))].push_back(
            entry);
    }

private:
    static Eigen::Vector4d quaternion(const Eigen::Matrix3d& k)
    {
        const Eigen::Quaterniond q(k);
        return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
    }
    double cellSize(std::uint32_t geometryB) const
    {
        // ‖ΔK‖_F ≤ 2√2 ‖Δq‖: cells of the tolerance in K keep matches within one cell step.
        return std::max(m_tolerance / std::max(m_radii[geometryB], 1e-300) / (2 * std::sqrt(2.0)), 1e-12);
    }
    static CellKey keyOf(std::uint32_t a, std::uint32_t b, const Eigen::Vector4d& q, double h)
    {
        CellKey key{a, b, {}};
        for (int i = 0; i < 4; ++i)
            key.cell[std::size_t(i)] = std::int64_t(std::floor(q[i] / h));
        return key;
    }
    long searchCell(const CellKey& key, const Eigen::Matrix3d& k) const
    {
        auto it = m_cells.find(key);
        if (it == m_cells.end())
            return -1;
        for (std::uint32_t e : it->second) {
            const CatalogEntry& entry = m_entries[e];
            if ((entry.relativeRotation - k).norm() * m_radii[entry.geometryB] <= m_tolerance)
                return long(e);
        }
        return -1;
    }

    const std::vector<CatalogEntry>& m_entries;
    const std::vector<double>& m_radii;
    double m_tolerance;
    std::unordered_map<CellKey, std::vector<std::uint32_t>, CellKeyHash> m_cells;
};

// A pair's entry as the index finds it: the orientation the entry is built for (the smaller
// geometry index moves; equal geometries try both) and the entry, or -1 for a new one.
struct PairLookup {
    std::uint32_t movingGeometry = 0, fixedGeometry = 0;
    Eigen::Matrix3d k;
    long entry = -1;
    bool reversed = false;
};

PairLookup lookUp(const Scene& scene, const EntryIndex* index, std::uint32_t a, std::uint32_t b)
{
    const ScenePart& partA = scene.parts[a];
    const ScenePart& partB = scene.parts[b];
    const bool swap = partA.geometry > partB.geometry;
    const ScenePart& moving = swap ? partB : partA;
    const ScenePart& fixed = swap ? partA : partB;
    PairLookup lookup{moving.geometry, fixed.geometry, moving.rotation.transpose() * fixed.rotation, -1, swap};
    if (!index)
        return lookup;
    lookup.entry = index->find(moving.geometry, fixed.geometry, lookup.k);
    if (lookup.entry < 0 && moving.geometry == fixed.geometry) {
        lookup.entry = index->find(fixed.geometry, moving.geometry, lookup.k.transpose());
        if (lookup.entry >= 0)
            lookup.reversed = !lookup.reversed;
    }
    return lookup;
}

// Pairs are looked up a block of rows at a time on the pool, against the index as it stood
// before the block, then recorded in pair order on one thread. A pair's lookup depends only on
// the entries of its own geometry pair (they are the index's keys), so it is the one-thread
// answer unless an earlier pair of the block added an entry for the same geometry pair: such
// pairs are looked up again, in order. The catalog is therefore the one of one thread looking
// up each pair in turn (what `build` does without a pool), down to the entry numbers.
constexpr std::size_t kPairsPerBlock = std::size_t(1) << 16;

std::uint64_t geometryPairKey(std::uint32_t a, std::uint32_t b)
{
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

}  // namespace

std::size_t ConstellationCatalog::pairIndex(std::size_t parts, std::uint32_t a, std::uint32_t b)
{
    return std::size_t(a) * parts - std::size_t(a) * (std::size_t(a) + 1) / 2 + (b - a - 1);
}

ConstellationCatalog ConstellationCatalog::build(const Scene& scene, const CatalogOptions& options, ThreadPool* pool)
{
    ConstellationCatalog catalog;
    const std::size_t n = scene.parts.size();
    catalog.m_parts = n;
    catalog.m_pairEntry.resize(catalog.pairCount());
    std::vector<double> radii(scene.geometries.size());
    for (std::size_t g = 0; g < radii.size(); ++g)
        radii[g] = radiusAboutOrigin(scene.geometries[g]);
    EntryIndex index(catalog.m_entries, radii, options.tolerance);
    const EntryIndex* lookupIndex = options.enabled ? &index : nullptr;

    std::vector<PairLookup> block;
    std::vector<std::size_t> rowStart;        // offsets of the block's rows in `block`
    std::unordered_set<std::uint64_t> grown;  // geometry pairs given an entry in this block
    std::size_t pair = 0;
    for (std::uint32_t firstRow = 0; firstRow < n;) {
        rowStart.assign(1, 0);
        std::uint32_t endRow = firstRow;
        while (endRow < n && rowStart.back() < kPairsPerBlock) {
            rowStart.push_back(rowStart.back() + (n - endRow - 1));
            ++endRow;
        }
        block.resize(rowStart.back());
        const auto lookUpRows = [&](std::size_t begin, std::size_t end) {
            for (std::size_t row = begin; row < end; ++row) {
                const std::uint32_t a = firstRow + std::uint32_t(row);
                for (std::uint32_t b = a + 1; b < n; ++b)
                    block[rowStart[row] + (b - a - 1)] = lookUp(scene, lookupIndex, a, b);
            }
        };
        if (pool)
            pool->parallelFor(endRow - firstRow, lookUpRows);

        grown.clear();
        for (std::uint32_t a = firstRow; a < endRow; ++a) {
            for (std::uint32_t b = a + 1; b < n; ++b, ++pair) {
                PairLookup& lookup = block[rowStart[a - firstRow] + (b - a - 1)];
                if (!pool)  // each pair in turn against the index as it stands
                    lookup = lookUp(scene, lookupIndex, a, b);
                const std::uint64_t key = geometryPairKey(lookup.movingGeometry, lookup.fixedGeometry);
                if (pool && !grown.empty() && grown.contains(key))
                    lookup = lookUp(scene, lookupIndex, a, b);
                if (lookup.entry < 0) {
                    lookup.entry = long(catalog.m_entries.size());
                    catalog.m_entries.push_back({lookup.movingGeometry, lookup.fixedGeometry, lookup.k, 0});
                    if (options.enabled) {
                        index.insert(std::uint32_t(lookup.entry));
                        grown.insert(key);
                    }
                }
                ++catalog.m_entries[std::size_t(lookup.entry)].pairCount;
                catalog.m_pairEntry[pair] = std::uint32_t(lookup.entry) | (lookup.reversed ? kReversedBit : 0u);
            }
        }
        firstRow = endRow;
    }
    return catalog;
}

PairConstellation ConstellationCatalog::constellationOf(std::uint32_t a, std::uint32_t b) const
{
    const bool swapped = a > b;
    if (swapped)
        std::swap(a, b);
    const std::uint32_t code = m_pairEntry[pairIndex(m_parts, a, b)];
    // For (b, a) the roles of moving and static swap once more.
    return {code & ~kReversedBit, bool(code & kReversedBit) != swapped};
}

std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> ConstellationCatalog::pairsByEntry() const
{
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> groups(m_entries.size());
    for (std::size_t e = 0; e < m_entries.size(); ++e)
        groups[e].reserve(m_entries[e].pairCount);
    std::size_t pair = 0;
    for (std::uint32_t a = 0; a < m_parts; ++a)
        for (std::uint32_t b = a + 1; b < m_parts; ++b, ++pair)
            groups[m_pairEntry[pair] & ~kReversedBit].emplace_back(a, b);
    return groups;
}

}  // namespace unbolt::gpu
