// Simplifying a closed mesh without letting it grow, for the closed copies of open parts
// (open_part_closing.h) and of LDraw parts (ldraw_import.cpp): the volumetric repair tiles flat
// faces with one quad per voxel, and the engine's work grows with the product of two parts'
// feature counts. Half-edge collapses keep a vertex only where it lies on the inner side of every
// face around the vertex it replaces, so each collapse cuts tetrahedra off the solid and never
// adds to it (the inner progressive hull of Sander et al., "Silhouette clipping", 2000): a copy
// that did not reach into a neighbour still does not.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <optional>
#include <vector>

namespace unbolt::gpu {

// `closed`: a closed, outward-oriented, manifold mesh. Collapses in the order of their quadric
// error (unweighted planes of the faces merged into a vertex) while it stays within
// `maximumDeviation`², so every merged face's plane stays that close to the kept vertex; no
// collapse turns a face by more than 60° or breaks the manifold. Flat regions become a few
// big triangles, concave edges keep their vertices. `locked` (empty, or a flag per vertex): the
// vertices that stay.
TriangleMesh simplifyInward(const TriangleMesh& closed, double maximumDeviation, const std::vector<char>& locked = {});

// Boxes around the pairs of non-adjacent triangles of `mesh` that cross, leaving out pairs whose
// two triangles (by their corners) are in `before` too: a simplification must not add any.
std::vector<BoundingBox> selfIntersections(const TriangleMesh& mesh, const TriangleMesh& before = {});

// The inward simplification of `mesh` by `deviation`, without crossing faces that `mesh` does
// not have: a collapse keeps the surface inside itself only locally, so across a wall thinner
// than `deviation` it can cut through the other side. The vertices around such crossings stay,
// and the rest is simplified again. Nothing where the result is not closed.
std::optional<TriangleMesh> simplifiedWithoutNewCrossings(const TriangleMesh& mesh, double deviation);

}  // namespace unbolt::gpu
