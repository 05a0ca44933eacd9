// The split-stack operator (see split_stack.h).
#include "unbolt/model/split_stack.h"

#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/planner.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace unbolt::model {
namespace {

// Connected components of the contact graph restricted to the parts with inside[p], each
// sorted, in order of their smallest part.
std::vector<std::vector<std::uint32_t>> components(const gpu::ContactGraph& contacts, const std::vector<char>& inside)
{
    std::vector<std::vector<std::uint32_t>> result;
    std::vector<char> seen(inside.size(), 0);
    for (std::uint32_t start = 0; start < inside.size(); ++start) {
        if (!inside[start] || seen[start])
            continue;
        std::vector<std::uint32_t> component{start};
        seen[start] = 1;
        for (std::size_t i = 0; i < component.size(); ++i)
            for (std::uint32_t q : contacts.neighbours[component[i]])
                if (inside[q] && !seen[q]) {
                    seen[q] = 1;
                    component.push_back(q);
                }
        std::sort(component.begin(), component.end());
        result.push_back(std::move(component));
    }
    return result;
}

// The principal direction of the points, oriented as split_stack.h says.
Eigen::Vector3d stackingAxis(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& mean,
                             const Eigen::Vector3d& up)
{
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points)
        covariance += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    Eigen::Vector3d axis = solver.eigenvectors().col(2).normalized();  // eigenvalues ascend
    const double along = axis.dot(up.normalized());
    if (std::abs(along) > 1e-9) {
        if (along < 0)
            axis = -axis;
    } else {
        Eigen::Index largest = 0;
        axis.cwiseAbs().maxCoeff(&largest);
        if (axis[largest] < 0)
            axis = -axis;
    }
    return axis;
}

}  // namespace

std::vector<Partition> SplitStack::partitions(const QString& name) const
{
    std::vector<Partition> result;
    for (const StackSection& section : sections)
        if (section.parts.size() >= 2)
            result.push_back({QStringLiteral("%1 %2").arg(name).arg(result.size() + 1), section.parts});
    return result;
}

SplitStack splitStack(const Assembly& assembly, const gpu::ContactGraph& contacts,
                      std::span<const std::uint32_t> separators)
{
    const std::size_t n = assembly.parts.size();
    if (contacts.neighbours.size() != n)
        throw SplitStackError("the contact graph does not belong to this assembly");
    std::vector<char> isSeparator(n, 0);
    for (std::uint32_t p : separators) {
        if (p >= n)
            throw SplitStackError("separator " + std::to_string(p) + " is out of range (the model has " +
                                  std::to_string(n) + " parts)");
        isSeparator[p] = 1;
    }
    SplitStack stack;
    std::vector<std::vector<std::uint32_t>> layers = components(contacts, isSeparator);
    if (layers.size() < 2)
        throw SplitStackError("split stack needs separators at two or more places along the stack (touching "
                              "separators count as one)");

    const std::vector<PartMass> masses = partMasses(blockingScene(assembly));
    std::vector<Eigen::Vector3d> centroids;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const std::vector<std::uint32_t>& layer : layers) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (std::uint32_t p : layer)
            c += masses[p].centroid;
        centroids.push_back(c / double(layer.size()));
        mean += centroids.back();
    }
    stack.origin = mean / double(layers.size());
    double spread = 0;
    for (const Eigen::Vector3d& c : centroids)
        spread = std::max(spread, (c - stack.origin).norm());
    if (!(spread > 1e-12 * std::max(1.0, stack.origin.norm())))
        throw SplitStackError("the separators' centroids coincide: pick separators at different heights");
    stack.axis = stackingAxis(centroids, stack.origin, assembly.up);
    const auto position = [&](const Eigen::Vector3d& p) { return stack.axis.dot(p - stack.origin); };

    std::vector<std::size_t> order(layers.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return position(centroids[a]) < position(centroids[b]); });
    for (std::size_t i : order) {
        stack.layers.push_back(layers[i]);
        stack.layerPositions.push_back(position(centroids[i]));
    }
    const double infinity = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k <= stack.layers.size(); ++k)
        stack.sections.push_back({{},
                                  k == 0 ? -infinity : stack.layerPositions[k - 1],
                                  k == stack.layers.size() ? infinity : stack.layerPositions[k]});

    std::vector<char> isOther(n, 0);
    for (std::uint32_t p = 0; p < n; ++p)
        isOther[p] = !isSeparator[p];
    for (const std::vector<std::uint32_t>& component : components(contacts, isOther)) {
        double lo = infinity, hi = -infinity;
        for (std::uint32_t p : component) {
            lo = std::min(lo, position(masses[p].centroid));
            hi = std::max(hi, position(masses[p].centroid));
        }
        const auto section = std::find_if(stack.sections.begin(), stack.sections.end(),
                                          [&](const StackSection& s) { return lo > s.from && hi < s.to; });
        std::vector<std::uint32_t>& into = section != stack.sections.end() ? section->parts : stack.unassigned;
        into.insert(into.end(), component.begin(), component.end());
    }
    for (StackSection& section : stack.sections)
        std::sort(section.parts.begin(), section.parts.end());
    std::sort(stack.unassigned.begin(), stack.unassigned.end());
    return stack;
}

}  // namespace unbolt::model
