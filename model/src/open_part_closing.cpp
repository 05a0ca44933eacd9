// Closing open parts for blocking (open_part_closing.h): the volumetric repair at a voxel chosen
// from the part's size, refined until the closed copy stays near the original.
#include "open_part_closing.h"

#include "import_support.h"
#include "unbolt/gpu/inward_simplification.h"
#include "volumetric_repair.h"

#include "unbolt/gpu/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace unbolt::model::detail {
namespace {

// The first voxel: 8 across the part's thinnest extent, kept within 1/400 and 1/50 of the
// assembly's diagonal (bounded work on thin parts, enough detail on big ones), and no coarser
// than the deviation bound allows (small parts in big assemblies).
constexpr double kVoxelsAcrossThinnest = 8;
constexpr double kFinestVoxelOfAssembly = 1.0 / 400;
constexpr double kCoarsestVoxelOfAssembly = 1.0 / 50;
// The bound: on the saw's CAD parts adaptive remeshing rounds sharp edges and thin features by
// 1.5 to 4 voxels (1.5 to 2 without adaptivity, at four times the triangles), the erosion below
// adds half a voxel, and the repair patches holes narrower than the narrow band (3 voxels); more
// than that is lost shape.
constexpr double kDeviationVoxels = 5;
// …and at most this share of the part's diagonal, so that small parts keep their shape instead
// of collapsing into a box of a few voxels.
constexpr double kDeviationOfPart = 1.0 / 20;
// A closed copy far bigger than the original costs the engine more than the open part (small
// open parts are cheap: their open features meet few others), so refining stops there.
constexpr double kTrianglesPerOriginal = 8;
constexpr std::size_t kTrianglesAnyway = 20000;
constexpr int kHalvings = 4;
// The remeshed surface bulges out of the original by up to about 0.8 voxel in concave edges
// (the dual contouring puts a cell's vertex at the mean of its edge crossings, off the corner);
// the repair erodes half a voxel in the volume, which leaves about 0.35 voxel there and keeps
// walls of one voxel (eroding more empties thin-walled housings, which then become skins), and
// skins (taken at the larger of half a voxel and the erosion around the surface) their thinnest.
constexpr double kErosionVoxels = 0.5;
constexpr int kSamplesPerEdge = 16;
// The accepted copy is simplified inward (inward_simplification.h) with each of these error
// bounds in voxels, and the one with the fewest triangles within the fidelity bound is kept: on
// the saw's bodies a bound of 2 voxels often cuts through thin walls or rounds sharp edges past
// the bound, half a voxel still halves the triangles.
constexpr double kSimplificationVoxels[] = {2.0, 1.0, 0.5};

// Calls visit(point) for the vertices of `t` and a barycentric grid of about `spacing` on it.
template <typename Visit>
void forEachSample(const gpu::TriangleVertices& t, double spacing, Visit&& visit)
{
    const double longest = std::max({(t.b - t.a).norm(), (t.c - t.b).norm(), (t.a - t.c).norm()});
    const int steps = std::clamp(int(std::ceil(longest / spacing)), 1, kSamplesPerEdge);
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; i + j <= steps; ++j)
            visit(t.a + (double(i) / steps) * (t.b - t.a) + (double(j) / steps) * (t.c - t.a));
}

double oneSidedDistance(const gpu::TriangleMesh& from, const gpu::TriangleBvh& to, double spacing)
{
    double worst = 0;
    for (const gpu::Triangle& tri : from.triangles) {
        const gpu::TriangleVertices t{from.vertices[tri[0]], from.vertices[tri[1]], from.vertices[tri[2]]};
        forEachSample(t, spacing, [&](const Eigen::Vector3d& p) { worst = std::max(worst, to.distanceTo(p)); });
    }
    return worst;
}

double firstVoxel(const gpu::BoundingBox& box, double assemblyDiagonal)
{
    const double thinnest = (box.max - box.min).minCoeff();
    const double voxel = std::clamp(thinnest / kVoxelsAcrossThinnest, assemblyDiagonal * kFinestVoxelOfAssembly,
                                    assemblyDiagonal * kCoarsestVoxelOfAssembly);
    return std::min(voxel, box.diagonal() * kDeviationOfPart);
}

// The repair at `voxel`, prepared; retried without adaptivity where adaptive quads leave a crack
// between thin walls. Empty where no closed surface came out.
OpenPartClosing repairAt(const gpu::TriangleMesh& open, double voxel)
{
    VolumetricRepairOptions options;
    options.voxelSize = voxel;
    options.erosion = kErosionVoxels * voxel;
    OpenPartClosing result;
    for (const double adaptivity : {0.5, 0.0}) {
        options.adaptivity = adaptivity;
        const VolumetricRepair repaired = repairVolumetrically(open, options);
        result.voxelSize = repaired.voxelSize;
        result.erosion = repaired.erosion;
        if (repaired.mesh.triangles.empty())
            return result;
        gpu::PreparedMesh prepared = gpu::prepareMesh(repaired.mesh);
        if (prepared.report.closed && !prepared.mesh.triangles.empty()) {
            result.mesh = std::move(prepared.mesh);
            result.skinned = repaired.skinned;
            return result;
        }
    }
    return result;
}

// Replaces the copy by its smallest inward simplification that stays closed, adds no crossing
// faces and keeps the deviation within the bound.
void simplifyWithinBound(const gpu::TriangleMesh& open, OpenPartClosing& closing)
{
    const gpu::TriangleMesh repaired = closing.mesh;
    for (const double voxels : kSimplificationVoxels) {
        std::optional<gpu::TriangleMesh> simplified =
            gpu::simplifiedWithoutNewCrossings(repaired, voxels * closing.voxelSize);
        if (!simplified || simplified->triangles.size() >= closing.mesh.triangles.size())
            continue;
        const double deviation = sampledHausdorffDistance(open, *simplified, closing.voxelSize / 2);
        if (deviation <= closing.bound) {
            closing.mesh = std::move(*simplified);
            closing.deviation = deviation;
        }
    }
}

QString percent(double share)
{
    return QString::number(100 * share, 'f', 1);
}

}  // namespace

double sampledHausdorffDistance(const gpu::TriangleMesh& a, const gpu::TriangleMesh& b, double spacing)
{
    if (a.triangles.empty() || b.triangles.empty())
        return std::numeric_limits<double>::infinity();
    const gpu::TriangleBvh treeA(a), treeB(b);
    return std::max(oneSidedDistance(a, treeB, spacing), oneSidedDistance(b, treeA, spacing));
}

OpenPartClosing closeOpenPart(const gpu::TriangleMesh& open, double assemblyDiagonal)
{
    const gpu::BoundingBox box = gpu::boundingBox(open);
    const double partBound = kDeviationOfPart * box.diagonal();
    const double triangleBudget =
        std::max(kTrianglesPerOriginal * double(open.triangles.size()), double(kTrianglesAnyway));
    double voxel = firstVoxel(box, assemblyDiagonal);
    OpenPartClosing best;
    for (int halving = 0; halving <= kHalvings; ++halving, voxel /= 2) {
        OpenPartClosing closing = repairAt(open, voxel);
        closing.bound = std::min(kDeviationVoxels * closing.voxelSize, partBound);
        closing.deviation = sampledHausdorffDistance(open, closing.mesh, closing.voxelSize / 2);
        const bool met = closing.deviation <= closing.bound;
        const bool tooBig = double(closing.mesh.triangles.size()) > triangleBudget;
        // The band-voxel limit raised the voxel: halving the request changes nothing.
        const bool finest = closing.voxelSize > 1.01 * voxel;
        if (!tooBig && (met || halving == 0 || closing.deviation < best.deviation))
            best = std::move(closing);
        if (met || finest || tooBig)
            break;
    }
    if (best.deviation <= best.bound)
        simplifyWithinBound(open, best);
    else
        best.mesh = {};
    return best;
}

void closeOpenGeometries(Assembly& assembly, const ImportOptions& options)
{
    if (!options.closeOpenParts || !volumetricRepairAvailable())
        return;
    const double diagonal = worldBoundingBox(assembly).diagonal();
    std::vector<int> instances(assembly.geometries.size(), 0);
    for (const Part& part : assembly.parts)
        ++instances[std::size_t(part.geometry)];
    int closedParts = 0;
    double worstShare = 0;  // of the part's diagonal
    QStringList keptOpen, skinned;
    for (std::size_t g = 0; g < assembly.geometries.size(); ++g) {
        Geometry& geometry = assembly.geometries[g];
        if (geometry.preparation.closed)
            continue;
        if (options.progress && !options.progress(0.9))
            throw ImportError(importTr("%1: import cancelled").arg(assembly.sourcePath).toStdString());
        OpenPartClosing closing = closeOpenPart(geometry.mesh, diagonal);
        if (closing.mesh.triangles.empty()) {
            keptOpen << geometry.name;
            continue;
        }
        if (closing.skinned)
            skinned << geometry.name;
        geometry.blockingMesh = std::move(closing.mesh);
        geometry.closingVoxel = closing.voxelSize;
        geometry.closingDeviation = closing.deviation;
        // So that the engine takes the copy as eroded instead of eroding it again, and contacts
        // of this part allow for it (blocking_scene.h).
        geometry.closingErosion = closing.erosion;
        closedParts += instances[g];
        worstShare = std::max(worstShare, closing.deviation / gpu::boundingBox(geometry.mesh).diagonal());
    }
    if (closedParts > 0)
        assembly.warnings << importTr("%n open part(s) closed volumetrically for blocking (the shown mesh is "
                                      "unchanged; the closed copy deviates at most %1% of the part's size)",
                                      nullptr, closedParts)
                                 .arg(percent(worstShare));
    if (!skinned.isEmpty())
        assembly.warnings << importTr(
                                 "%n of the closed geometries had holes too wide to tell inside from outside: a skin "
                                 "half a voxel thick around the surface stands for them: %1",
                                 nullptr, int(skinned.size()))
                                 .arg(skinned.join(QStringLiteral(", ")));
    if (!keptOpen.isEmpty())
        assembly.warnings << importTr("%n open geometry(ies) could not be closed within the fidelity bound and stay "
                                      "open for blocking (slower, less reliable): %1",
                                      nullptr, int(keptOpen.size()))
                                 .arg(keptOpen.join(QStringLiteral(", ")));
}

}  // namespace unbolt::model::detail
