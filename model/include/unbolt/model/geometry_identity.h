// Finding identical geometries in files that bake every part into world coordinates
// (DESIGN.md §2): a canonical signature buckets candidates, a rigid match confirms them.
#pragma once

#include "unbolt/model/assembly.h"

#include <optional>
#include <vector>

namespace unbolt::model {

// Finds a proper rigid motion T (det = +1, so mirror images never match) with
// other.vertices ≈ T(reference.vertices) vertex by vertex within `tolerance`, and the same
// triangles under that vertex correspondence.
std::optional<RigidTransform> matchGeometry(const gpu::TriangleMesh& reference, const gpu::TriangleMesh& other,
                                            double tolerance);

// The proper rigid motions S that map the mesh's vertices onto its vertices within
// `tolerance`: the symmetries by which the frames of two congruent parts may differ, the
// identity first. A very symmetric mesh gives those found among the first few hundred
// candidate frames.
std::vector<RigidTransform> geometrySymmetries(const gpu::TriangleMesh& mesh, double tolerance);

// Replaces every geometry that equals an earlier one by a reference to it, composing the part
// transforms, and drops the geometries no part uses any more. Returns the number of parts
// that were redirected.
int mergeIdenticalGeometries(Assembly& assembly);

}  // namespace unbolt::model
