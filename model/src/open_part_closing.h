// Closing the open parts of mesh and B-rep files (glTF, OBJ, STL, STEP, …) for the blocking
// engine (DESIGN.md §2, and §3 "open or non-manifold geometry"): the engine keeps every feature
// pair that touches an open edge, which explodes on big CAD parts, so each open geometry gets a
// closed copy from the volumetric repair for blocking only, accepted where its sampled Hausdorff
// distance to the original stays within a fidelity bound. The shown mesh stays as imported.
#pragma once

#include "unbolt/gpu/mesh.h"
#include "unbolt/model/assembly.h"
#include "unbolt/model/assembly_import.h"

namespace unbolt::model::detail {

// The two-sided Hausdorff distance between two surfaces, sampled at every triangle's vertices
// and a barycentric grid of about `spacing` (capped per triangle); infinity when one is empty.
double sampledHausdorffDistance(const gpu::TriangleMesh& a, const gpu::TriangleMesh& b, double spacing);

struct OpenPartClosing {
    gpu::TriangleMesh mesh;  // closed, prepared; empty: no voxel met the bound
    double voxelSize = 0;    // the last voxel edge tried
    double deviation = 0;    // its sampled two-sided Hausdorff distance to the original
    double bound = 0;        // the deviation it had to stay within
    double erosion = 0;      // how far the repair took the surface inside the original (0 for a skin)
    bool skinned = false;    // closed as a thin skin (holes too wide to tell inside from outside)
};

// Closes one open geometry: the first voxel from the part's thinnest extent, kept between
// 1/400 and 1/50 of `assemblyDiagonal` and at most 1/20 of the part's diagonal; then halved (at
// most 4 times) while the deviation exceeds 5 voxels or 1/20 of the part's diagonal, unless the
// copy would have more than 8 times the original's triangles (and over 20,000). The accepted
// copy is then simplified inward where that stays within the bound (never growing the copy).
OpenPartClosing closeOpenPart(const gpu::TriangleMesh& open, double assemblyDiagonal);

// Gives every open geometry of a mesh or B-rep import its closed blocking mesh where
// options.closeOpenParts (and OpenVDB) allow, and says so in the warnings: how many parts were
// closed, with the worst deviation, and which geometries stay open.
void closeOpenGeometries(Assembly& assembly, const ImportOptions& options);

}  // namespace unbolt::model::detail
