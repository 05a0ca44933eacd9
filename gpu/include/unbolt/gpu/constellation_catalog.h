// The constellation catalog (DESIGN.md §2, paper §3.1): pairs of parts whose C-space obstacle
// is the same up to a rigid motion share one entry.
//
// For A moving and B static, M = B ⊖ A = R_A·C_K + (t_B − t_A) with C_K = K·G_B ⊖ G_A and
// K = R_Aᵀ R_B, so an entry is keyed by (geometry A, geometry B, K) alone; C_BA = −C_AB lets one
// entry serve both orders.
#pragma once

#include "unbolt/gpu/scene.h"

#include <cstdint>
#include <vector>

namespace unbolt::gpu {

class ThreadPool;

struct CatalogEntry {
    std::uint32_t geometryA = 0;                                     // moving
    std::uint32_t geometryB = 0;                                     // static
    Eigen::Matrix3d relativeRotation = Eigen::Matrix3d::Identity();  // K of the first pair
    std::uint32_t pairCount = 0;
};

// How an unordered pair {a < b} uses its entry: `reversed` means the entry was built for b
// moving and a static, so C_ab = −C_ba.
struct PairConstellation {
    std::uint32_t entry = 0;
    bool reversed = false;
};

struct CatalogOptions {
    // Entries match when ‖K − K_entry‖_F · radius(G_B) ≤ tolerance (absolute length: keep it
    // far below ε).
    double tolerance = 0;
    // Off: every pair gets its own entry (for timing the catalog's effect).
    bool enabled = true;
};

class ConstellationCatalog {
public:
    ConstellationCatalog() = default;
    // With a pool, pairs are looked up on its threads; the catalog is the same either way.
    static ConstellationCatalog build(const Scene& scene, const CatalogOptions& options, ThreadPool* pool = nullptr);

    const std::vector<CatalogEntry>& entries() const { return m_entries; }
    std::size_t partCount() const { return m_parts; }
    std::size_t pairCount() const { return m_parts * (m_parts - (m_parts > 0 ? 1 : 0)) / 2; }
    // Entries over the obstacles needed without reuse (unordered pairs).
    double exhaustion() const { return pairCount() ? double(m_entries.size()) / double(pairCount()) : 0.0; }

    PairConstellation constellationOf(std::uint32_t a, std::uint32_t b) const;  // a != b, any order
    // All pairs (a < b) of each entry, for processing grouped by entry.
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> pairsByEntry() const;

    static std::size_t pairIndex(std::size_t parts, std::uint32_t a, std::uint32_t b);  // a < b

private:
    std::size_t m_parts = 0;
    std::vector<CatalogEntry> m_entries;
    std::vector<std::uint32_t> m_pairEntry;  // entry | reversed bit (top)
};

}  // namespace unbolt::gpu
