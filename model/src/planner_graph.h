// The contact graph seen by the planner: units (parts or fused partitions) as nodes, an edge
// where members of two units touch. The split check asks whether removing one unit would
// break a connected group of the present units apart.
#pragma once

#include "unbolt/gpu/contact_graph.h"

#include <cstdint>
#include <span>
#include <vector>

namespace unbolt::model {

class UnitGraph {
public:
    // `unitOf[p]` is p's unit, −1 for parts outside the (sub-)assembly being planned.
    UnitGraph(const gpu::ContactGraph& contacts, const std::vector<std::vector<std::uint32_t>>& units,
              const std::vector<int>& unitOf);

    int unitCount() const { return int(m_offsets.size()) - 1; }
    std::span<const int> neighbours(int u) const
    {
        return {m_adjacency.data() + m_offsets[std::size_t(u)],
                std::size_t(m_offsets[std::size_t(u) + 1] - m_offsets[std::size_t(u)])};
    }
    // Connected components of the units with inside[u] (−1 for the others), numbered in order
    // of their first unit.
    std::vector<int> components(const std::vector<char>& inside) const;

private:
    std::vector<int> m_offsets, m_adjacency;
};

// Would removing unit u split what it touches among the units with alive[v]? Searches from
// each of u's neighbours at once, one step each in turn, and stops as soon as they have all
// met (no split) or one has run out (a split): the cost is that of the smaller side, so a
// check stays local even in a graph of thousands of units.
class SplitCheck {
public:
    explicit SplitCheck(int unitCount);
    bool splits(const UnitGraph& graph, int u, const std::vector<char>& alive);

private:
    int find(int group);

    std::vector<int> m_stamp, m_owner;
    int m_generation = 0;
    std::vector<int> m_parent;
    std::vector<std::vector<int>> m_queues;
    std::vector<std::size_t> m_heads;
    std::vector<int> m_live;
};

}  // namespace unbolt::model
