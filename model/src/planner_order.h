// The choice of the reverse-assembly ordering (DESIGN.md §5, step 3): among the candidates, one
// that touches the foundation before one that does not, then the one nearest to the
// foundation's running centroid, ties to the lower unit index. A k-d tree over the units'
// centroids, with per-node counts of the candidates of each kind, answers that in about log n
// per step instead of a pass over every candidate; a candidate's key is the same expression as
// in that pass, so the choice is the same.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace unbolt::model {

class NearestCandidate {
public:
    explicit NearestCandidate(const std::vector<Eigen::Vector3d>& centroids);  // one per unit

    bool empty() const { return m_nodes.empty() || m_nodes.front().count[0] + m_nodes.front().count[1] == 0; }
    bool contains(int u) const { return m_kind[std::size_t(u)] >= 0; }
    void insert(int u, bool touching);
    void erase(int u);
    void setTouching(int u);  // a candidate that now touches the foundation (no-op otherwise)
    // The candidate to attach next (empty() must be false).
    int best(const Eigen::Vector3d& mean) const;

private:
    struct Node {
        Eigen::Vector3d lo, hi;  // the box of its units' centroids
        int begin = 0, end = 0;  // its units: m_order[begin, end)
        int left = -1, right = -1;
        std::array<int, 2> count{0, 0};  // candidates not touching, touching
    };
    int build(int begin, int end);
    void add(int u, int kind, int delta);
    void search(int node, int kind, const Eigen::Vector3d& mean, int& best, double& bestKey) const;

    const std::vector<Eigen::Vector3d>* m_centroids;
    std::vector<int> m_order, m_position, m_kind;  // m_kind: −1 not a candidate, 0, 1 (touching)
    std::vector<Node> m_nodes;
};

}  // namespace unbolt::model
