// The split-stack operator (paper §4.3): the user picks separating parts of a stack-shaped
// assembly; the parts between consecutive separators, and those below the first and above the
// last, become partitions, so the stack is planned as a few sub-assemblies.
//
// Precisely:
// 1. Separator layers are the connected components of the contact graph restricted to the
//    separators (a single separator is a layer of its own; a ring of touching floor segments
//    is one layer). Each layer's centroid is the mean of its parts' centroids (partMasses).
// 2. The stacking axis is the least-squares line through the layer centroids: through their
//    mean, along the principal direction of their covariance (for two layers, the line through
//    both). It points up (axis·up > 0); an axis perpendicular to `up` has its largest
//    coordinate positive. At least two layers are needed.
// 3. A part's position is the projection of its centroid on the axis; layers are sorted by
//    their centroid's position s_1 ≤ … ≤ s_m, giving m + 1 sections: (−∞, s_1), (s_1, s_2), …,
//    (s_m, ∞).
// 4. The other parts fall into the connected components of the contact graph restricted to
//    non-separators. A component whose members' positions all lie strictly inside one section
//    belongs to that section; one that reaches across a layer belongs to none (`unassigned`).
// 5. Each section's parts (all its components together, as the paper fuses them greedily) form
//    one partition if they are two or more; the separators themselves stay single parts.
#pragma once

#include "unbolt/gpu/contact_graph.h"
#include "unbolt/model/assembly.h"
#include "unbolt/model/project_data.h"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace unbolt::model {

// Separators the operator cannot work with: fewer than two layers, a part out of range,
// layers whose centroids coincide.
class SplitStackError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

struct StackSection {
    std::vector<std::uint32_t> parts;  // sorted; may be empty
    double from = 0, to = 0;           // axial positions of the bounding layers (±∞ at the ends)
};

struct SplitStack {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // mean of the layer centroids
    Eigen::Vector3d axis = Eigen::Vector3d::UnitY();   // unit stacking direction
    std::vector<std::vector<std::uint32_t>> layers;    // separator layers, sorted along the axis
    std::vector<double> layerPositions;                // their centroids' positions
    std::vector<StackSection> sections;                // layers.size() + 1: below, between…, above
    std::vector<std::uint32_t> unassigned;             // in components reaching across a layer

    // The partitions to fuse: sections with two or more parts, bottom to top, named by `name`
    // with the section's number among them ("Stack 1", …).
    std::vector<Partition> partitions(const QString& name) const;
};

SplitStack splitStack(const Assembly& assembly, const gpu::ContactGraph& contacts,
                      std::span<const std::uint32_t> separators);

}  // namespace unbolt::model
