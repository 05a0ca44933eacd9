// The contact graph (DESIGN.md §4): pairs whose surfaces come within δ, with an estimate of
// the contact area and B's clustered outward normals, and local blocking from those normals.
#pragma once

#include "unbolt/gpu/scene.h"
#include "unbolt/gpu/task_control.h"
#include "unbolt/gpu/triangle_geometry.h"

#include <cstdint>
#include <span>
#include <vector>

namespace unbolt::gpu {

struct ContactOptions {
    // Contact tolerance (absolute) between the surfaces as modelled: a pair whose geometries
    // came already eroded (Scene::alreadyEroded, e_A and e_B) is allowed δ + e_A + e_B, since
    // their copies lie that much further apart than the parts they stand for (pairDelta()).
    double delta = 0;
    double facingCosine = -0.5;        // triangle pairs count when n_A·n_B ≤ this
    double normalClusterAngle = 0.02;  // radians: normals closer than this merge
};

struct Contact {
    std::uint32_t a = 0, b = 0;  // a < b
    double distance = 0;         // closest approach of the surfaces
    double area = 0;             // estimated contact area
    // World-frame outward normals of b's surface where it touches a, clustered. Moving a by d
    // pushes into b iff d·n < 0 for one of them; moving b by d pushes into a iff d·n > 0.
    std::vector<Eigen::Vector3d> normals;
};

struct ContactGraph {
    std::size_t partCount = 0;
    std::vector<Contact> contacts;  // sorted by (a, b)
    std::vector<std::vector<std::uint32_t>> neighbours;

    const Contact* find(std::uint32_t a, std::uint32_t b) const;
    // Local blocking (paper §1.1): `blocker` blocks `moving` along d iff they touch and d
    // points into the blocker at one of the contact normals.
    bool locallyBlocks(std::uint32_t moving, std::uint32_t blocker, const Eigen::Vector3d& d,
                       double tolerance = 1e-9) const;
};

// The present non-members that locally block `members` (moving as one) along d: the OR of
// locallyBlocks over members, for the statistics of paper §5 (all parts when present is empty).
std::vector<std::uint32_t> localBlockers(const ContactGraph& graph, std::span<const std::uint32_t> members,
                                         const Eigen::Vector3d& d, const std::vector<char>& present = {});

// The default δ: 2ε plus 1e-4 of the assembly diagonal.
double defaultContactDelta(double epsilon, double assemblyDiagonal);

// True when one triangle's vertices all lie more than `distance` (and a margin for rounding) on
// one side of the other's plane, so that the triangles are surely farther apart than that: a
// cheap test that spares the exact distance or intersection test (triangle_geometry.h) for
// most candidate pairs of the contact search and the overlap check, without changing them.
bool fartherApartThan(const TriangleVertices& s, const TriangleVertices& t, double distance);
// The distance fartherApartThan() proves, less its margin: > 0 also proves that they do not
// intersect (−∞ where neither plane separates them).
double planeGap(const TriangleVertices& s, const TriangleVertices& t);

// The tolerance the contact graph allows parts a and b (see ContactOptions::delta).
double pairDelta(const Scene& scene, const ContactOptions& options, std::uint32_t a, std::uint32_t b);

ContactGraph buildContactGraph(const Scene& scene, const ContactOptions& options, TaskControl* control = nullptr);

}  // namespace unbolt::gpu
