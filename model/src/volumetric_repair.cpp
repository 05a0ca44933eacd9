// The volumetric repair of open part meshes through OpenVDB (volumetric_repair.h): mesh → level
// set (the sign from OpenVDB's exterior flood fill, which tolerates T-junctions, overlapping
// pieces and gaps narrower than the band), distances measured again from the surface that sign
// gives, then volumeToMesh with adaptivity. All OpenVDB code of the model lives in this one
// translation unit.
#include "volumetric_repair.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace unbolt::model::detail {
namespace {

gpu::TriangleMesh toMesh(const std::vector<openvdb::Vec3s>& points, const std::vector<openvdb::Vec3I>& triangles,
                         const std::vector<openvdb::Vec4I>& quads)
{
    gpu::TriangleMesh mesh;
    mesh.vertices.reserve(points.size());
    for (const openvdb::Vec3s& p : points)
        mesh.vertices.emplace_back(p.x(), p.y(), p.z());
    mesh.triangles.reserve(triangles.size() + 2 * quads.size());
    // OpenVDB winds its polygons clockwise seen from outside; the engine wants them outward.
    for (const openvdb::Vec3I& t : triangles)
        mesh.triangles.push_back({t[0], t[2], t[1]});
    for (const openvdb::Vec4I& q : quads) {
        mesh.triangles.push_back({q[0], q[2], q[1]});
        mesh.triangles.push_back({q[0], q[3], q[2]});
    }
    return mesh;
}

}  // namespace

VolumetricRepair repairVolumetrically(const gpu::TriangleMesh& soup, const VolumetricRepairOptions& options)
{
    static std::once_flag initialized;
    std::call_once(initialized, [] { openvdb::initialize(); });

    constexpr float halfWidth = 3.0f;
    VolumetricRepair result;
    const double area = gpu::surfaceArea(soup);
    result.voxelSize =
        std::max(options.voxelSize, std::sqrt(area * 2 * double(halfWidth) / std::max(1.0, options.maximumBandVoxels)));
    if (soup.triangles.empty() || !(area > 0))
        return result;

    std::vector<openvdb::Vec3s> points;
    points.reserve(soup.vertices.size());
    for (const Eigen::Vector3d& v : soup.vertices)
        points.emplace_back(float(v.x()), float(v.y()), float(v.z()));
    std::vector<openvdb::Vec3I> triangles;
    triangles.reserve(soup.triangles.size());
    for (const gpu::Triangle& t : soup.triangles)
        triangles.emplace_back(t[0], t[1], t[2]);
    const std::vector<openvdb::Vec4I> noQuads;

    const openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(result.voxelSize);
    std::vector<openvdb::Vec3s> outPoints;
    std::vector<openvdb::Vec3I> outTriangles;
    std::vector<openvdb::Vec4I> outQuads;
    // meshToLevelSet measures the distance to every triangle, also to the faces inside the part
    // where its pieces overlap (a stud standing on a face): eroding that field would crack the
    // part along them. The Eikonal solve measures from the sign change, the real surface, only.
    const openvdb::FloatGrid::Ptr levelSet = openvdb::tools::sdfToSdf(
        *openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*transform, points, triangles, noQuads, halfWidth));
    result.erosion = options.erosion + options.erosionPerVoxel * result.voxelSize;
    openvdb::tools::volumeToMesh(*levelSet, outPoints, outTriangles, outQuads, -result.erosion, options.adaptivity);
    if (outQuads.empty() && outTriangles.empty()) {
        // No inside found: close a skin around the surface instead.
        const openvdb::FloatGrid::Ptr distance = openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(
            *transform, points, triangles, noQuads, halfWidth);
        // The skin lies outside the faces, so it is not eroded at all.
        openvdb::tools::volumeToMesh(*distance, outPoints, outTriangles, outQuads,
                                     std::max(0.5 * result.voxelSize, options.erosion), options.adaptivity);
        result.skinned = true;
        result.erosion = 0;
    }
    result.mesh = toMesh(outPoints, outTriangles, outQuads);
    return result;
}

}  // namespace unbolt::model::detail
