// The ordering's nearest candidate (see planner_order.h).
#include "planner_order.h"

#include <algorithm>
#include <numeric>

namespace unbolt::model {

namespace {

constexpr int kLeafSize = 8;

// The squared distance from `mean` to the box: at most the key of any point in it, up to the
// rounding of a different order of summation, which `kSlack` covers.
double boxDistance(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& mean)
{
    double sum = 0;
    for (int d = 0; d < 3; ++d) {
        const double gap = std::max({lo[d] - mean[d], mean[d] - hi[d], 0.0});
        sum += gap * gap;
    }
    return sum;
}

constexpr double kSlack = 1 - 1e-9;

}  // namespace

NearestCandidate::NearestCandidate(const std::vector<Eigen::Vector3d>& centroids)
    : m_centroids(&centroids), m_order(centroids.size()), m_position(centroids.size()), m_kind(centroids.size(), -1)
{
    std::iota(m_order.begin(), m_order.end(), 0);
    if (!centroids.empty())
        build(0, int(centroids.size()));
    for (std::size_t i = 0; i < m_order.size(); ++i)
        m_position[std::size_t(m_order[i])] = int(i);
}

int NearestCandidate::build(int begin, int end)
{
    const int index = int(m_nodes.size());
    m_nodes.emplace_back();
    Eigen::Vector3d lo = (*m_centroids)[std::size_t(m_order[std::size_t(begin)])], hi = lo;
    for (int i = begin; i < end; ++i) {
        lo = lo.cwiseMin((*m_centroids)[std::size_t(m_order[std::size_t(i)])]);
        hi = hi.cwiseMax((*m_centroids)[std::size_t(m_order[std::size_t(i)])]);
    }
    m_nodes[std::size_t(index)].lo = lo;
    m_nodes[std::size_t(index)].hi = hi;
    m_nodes[std::size_t(index)].begin = begin;
    m_nodes[std::size_t(index)].end = end;
    if (end - begin <= kLeafSize)
        return index;
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const int middle = begin + (end - begin) / 2;
    std::nth_element(m_order.begin() + begin, m_order.begin() + middle, m_order.begin() + end, [&](int a, int b) {
        const double x = (*m_centroids)[std::size_t(a)][axis], y = (*m_centroids)[std::size_t(b)][axis];
        return x < y || (x == y && a < b);
    });
    const int left = build(begin, middle);
    const int right = build(middle, end);
    m_nodes[std::size_t(index)].left = left;
    m_nodes[std::size_t(index)].right = right;
    return index;
}

void NearestCandidate::add(int u, int kind, int delta)
{
    const int at = m_position[std::size_t(u)];
    for (int node = 0; node >= 0;) {
        Node& n = m_nodes[std::size_t(node)];
        n.count[std::size_t(kind)] += delta;
        node = n.left < 0 ? -1 : at < m_nodes[std::size_t(n.left)].end ? n.left : n.right;
    }
}

void NearestCandidate::insert(int u, bool touching)
{
    if (contains(u))
        return;
    m_kind[std::size_t(u)] = touching ? 1 : 0;
    add(u, m_kind[std::size_t(u)], 1);
}

void NearestCandidate::erase(int u)
{
    if (!contains(u))
        return;
    add(u, m_kind[std::size_t(u)], -1);
    m_kind[std::size_t(u)] = -1;
}

void NearestCandidate::setTouching(int u)
{
    if (m_kind[std::size_t(u)] != 0)
        return;
    add(u, 0, -1);
    m_kind[std::size_t(u)] = 1;
    add(u, 1, 1);
}

int NearestCandidate::best(const Eigen::Vector3d& mean) const
{
    const int kind = m_nodes.front().count[1] > 0 ? 1 : 0;
    int best = -1;
    double bestKey = 0;
    search(0, kind, mean, best, bestKey);
    return best;
}

void NearestCandidate::search(int node, int kind, const Eigen::Vector3d& mean, int& best, double& bestKey) const
{
    const Node& n = m_nodes[std::size_t(node)];
    if (n.count[std::size_t(kind)] == 0)
        return;
    if (best >= 0 && boxDistance(n.lo, n.hi, mean) * kSlack > bestKey)
        return;
    if (n.left < 0) {
        for (int i = n.begin; i < n.end; ++i) {
            const int x = m_order[std::size_t(i)];
            if (m_kind[std::size_t(x)] != kind)
                continue;
            const double key = ((*m_centroids)[std::size_t(x)] - mean).squaredNorm();
            if (best < 0 || key < bestKey || (key == bestKey && x < best)) {
                best = x;
                bestKey = key;
            }
        }
        return;
    }
    const Node& l = m_nodes[std::size_t(n.left)];
    const Node& r = m_nodes[std::size_t(n.right)];
    const bool leftFirst = boxDistance(l.lo, l.hi, mean) <= boxDistance(r.lo, r.hi, mean);
    search(leftFirst ? n.left : n.right, kind, mean, best, bestKey);
    search(leftFirst ? n.right : n.left, kind, mean, best, bestKey);
}

}  // namespace unbolt::model
