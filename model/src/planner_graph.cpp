// The planner's unit graph and split check (see planner_graph.h).
#include "planner_graph.h"

#include <algorithm>

namespace unbolt::model {

UnitGraph::UnitGraph(const gpu::ContactGraph& contacts, const std::vector<std::vector<std::uint32_t>>& units,
                     const std::vector<int>& unitOf)
{
    m_offsets.assign(units.size() + 1, 0);
    std::vector<int> list;
    for (std::size_t u = 0; u < units.size(); ++u) {
        list.clear();
        for (std::uint32_t p : units[u]) {
            if (p >= contacts.neighbours.size())
                continue;
            for (std::uint32_t q : contacts.neighbours[p]) {
                const int v = q < unitOf.size() ? unitOf[q] : -1;
                if (v >= 0 && v != int(u))
                    list.push_back(v);
            }
        }
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        m_adjacency.insert(m_adjacency.end(), list.begin(), list.end());
        m_offsets[u + 1] = int(m_adjacency.size());
    }
}

std::vector<int> UnitGraph::components(const std::vector<char>& inside) const
{
    std::vector<int> component(std::size_t(unitCount()), -1);
    std::vector<int> stack;
    int next = 0;
    for (int seed = 0; seed < unitCount(); ++seed) {
        if (!inside[std::size_t(seed)] || component[std::size_t(seed)] >= 0)
            continue;
        component[std::size_t(seed)] = next;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            for (int v : neighbours(u))
                if (inside[std::size_t(v)] && component[std::size_t(v)] < 0) {
                    component[std::size_t(v)] = next;
                    stack.push_back(v);
                }
        }
        ++next;
    }
    return component;
}

SplitCheck::SplitCheck(int unitCount) : m_stamp(std::size_t(unitCount), 0), m_owner(std::size_t(unitCount), 0) {}

int SplitCheck::find(int group)
{
    while (m_parent[std::size_t(group)] != group)
        group = m_parent[std::size_t(group)] = m_parent[std::size_t(m_parent[std::size_t(group)])];
    return group;
}

bool SplitCheck::splits(const UnitGraph& graph, int u, const std::vector<char>& alive)
{
    const int mark = ++m_generation;
    int groups = 0;
    m_parent.clear();
    m_live.clear();
    for (int v : graph.neighbours(u)) {
        if (!alive[std::size_t(v)])
            continue;
        if (groups == int(m_queues.size())) {
            m_queues.emplace_back();
            m_heads.push_back(0);
        }
        m_queues[std::size_t(groups)].assign(1, v);
        m_heads[std::size_t(groups)] = 0;
        m_parent.push_back(groups);
        m_live.push_back(groups);
        m_stamp[std::size_t(v)] = mark;
        m_owner[std::size_t(v)] = groups;
        ++groups;
    }
    if (groups <= 1)
        return false;
    int remaining = groups;
    for (;;) {
        for (std::size_t i = 0; i < m_live.size(); ++i) {
            const int g = m_live[i];
            if (m_parent[std::size_t(g)] != g)
                continue;  // merged into another search during this turn
            std::vector<int>& queue = m_queues[std::size_t(g)];
            std::size_t& head = m_heads[std::size_t(g)];
            if (head == queue.size())
                return true;  // this side is closed off from the others
            const int x = queue[head++];
            for (int y : graph.neighbours(x)) {
                if (y == u || !alive[std::size_t(y)])
                    continue;
                if (m_stamp[std::size_t(y)] != mark) {
                    m_stamp[std::size_t(y)] = mark;
                    m_owner[std::size_t(y)] = g;
                    queue.push_back(y);
                    continue;
                }
                const int other = find(m_owner[std::size_t(y)]);
                if (other == g)
                    continue;
                // Two searches met: one keeps going with what the other had left to visit.
                std::vector<int>& rest = m_queues[std::size_t(other)];
                queue.insert(queue.end(), rest.begin() + std::ptrdiff_t(m_heads[std::size_t(other)]), rest.end());
                m_parent[std::size_t(other)] = g;
                if (--remaining == 1)
                    return false;
            }
        }
        std::erase_if(m_live, [&](int g) { return m_parent[std::size_t(g)] != g; });
    }
}

}  // namespace unbolt::model
