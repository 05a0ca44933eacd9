// Closing open or self-overlapping surface soups by a volumetric repair (DESIGN.md §2): the
// triangles become a narrow-band level set, which is meshed again with adaptive resolution.
// Built only with OpenVDB (volumetric_repair.cpp holds all OpenVDB code of the model).
#pragma once

#include "unbolt/gpu/mesh.h"

#include <cstddef>
#include <string>

namespace unbolt::model::detail {

struct VolumetricRepairOptions {
    // Voxel edge in model units; raised where the part's surface would need more than
    // `maximumBandVoxels` narrow-band voxels.
    double voxelSize = 1.0;
    // volumeToMesh's adaptivity in [0, 1]: 0 keeps one quad per voxel face, higher merges flat regions.
    double adaptivity = 0.5;
    double maximumBandVoxels = 2.0e7;
    // The surface is taken this far inside the level set: an erosion in the volume, which
    // (unlike the engine's per-vertex offset) cannot fold on the remeshed surface, plus
    // `erosionPerVoxel` times the voxel edge actually used (kMeshingDeviationVoxels covers the
    // remeshing's error).
    double erosion = 0;
    double erosionPerVoxel = 0;
};

// How far volumeToMesh's surface can lie outside the level set's iso-surface, in voxels: its
// polygons cut across concave edges, by up to 0.93 voxel where a stud meets the face it stands
// on (measured on LDraw parts at adaptivity 0.5), and that is where the socket of a part fitted
// onto the stud has its mouth. An erosion of at least this keeps parts that fit from overlapping.
constexpr double kMeshingDeviationVoxels = 1.0;

struct VolumetricRepair {
    gpu::TriangleMesh mesh;  // empty when the repair gave nothing
    double voxelSize = 0;    // the voxel edge actually used
    double erosion = 0;      // the erosion actually used (0 for a skin)
    // The soup had holes wider than the narrow band, so inside and outside could not be told
    // apart: the result is a closed skin of half a voxel around the surface instead.
    bool skinned = false;
};

// Without OpenVDB (volumetricRepairAvailable() false) it returns an empty repair; `soup` in any orientation, with
// overlaps and T-junctions.
VolumetricRepair repairVolumetrically(const gpu::TriangleMesh& soup, const VolumetricRepairOptions& options);

}  // namespace unbolt::model::detail
