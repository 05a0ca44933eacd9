// The assembly of DESIGN.md §2: parts (rigid bodies) placed in the world, sharing geometries.
#pragma once

#include "unbolt/gpu/mesh.h"
#include "unbolt/gpu/mesh_preparation.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <array>
#include <vector>

namespace unbolt::model {

// x_world = rotation * x_local + translation, rotation proper (det = +1).
struct RigidTransform {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();

    Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
    bool operator==(const RigidTransform&) const = default;
};

// A mesh in its local frame, prepared (welded, oriented, classified), shared by its instances.
struct Geometry {
    QString name;
    gpu::TriangleMesh mesh;  // as imported: shown, exported and compared on reimport
    gpu::MeshPreparationReport preparation;
    // An open `mesh` closed for the blocking engine only (open_part_closing.h; LDraw parts in
    // ldraw_import.cpp), so that the engine need not keep every feature pair touching an open
    // edge; empty: it takes `mesh`.
    gpu::TriangleMesh blockingMesh;
    double closingVoxel = 0;      // the voxel edge of that volumetric closing
    double closingDeviation = 0;  // its sampled two-sided Hausdorff distance to `mesh` (0: not measured)
    // How far the closing took `blockingMesh` inside the part's surface (its erosion in the
    // volume, model units; 0 for a skin, which lies around the surface): the engine does not
    // erode such a copy again, and contacts allow for twice it (blocking_scene.h).
    double closingErosion = 0;
};

// What the blocking engine sees of `geometry`: the closed copy where there is one.
const gpu::TriangleMesh& blockingMesh(const Geometry& geometry);

struct Part {
    QString name;      // unique within the assembly (the node path where plain names repeat)
    QString nodePath;  // the scene path of the node in the source file
    int geometry = -1;
    RigidTransform transform;
    std::array<float, 4> colour{0.72f, 0.72f, 0.74f, 1.0f};  // linear RGBA
    bool visible = true;                                     // shown in the viewport
    // The file's own building order where it has one (LDraw "0 STEP"): the step, counted over
    // the whole model in reading order with sub-models before the step that places them; -1: none.
    int officialStep = -1;
};

// A part of the file that was not imported, and why.
struct DroppedPart {
    QString nodePath;
    QString reason;
};

// How shared geometry was found: the file's own instancing, or equal canonical forms.
struct InstancingStatistics {
    int fileInstances = 0;      // parts that reuse a geometry by the file's instancing
    int detectedInstances = 0;  // parts matched to another geometry by canonical form
};

struct Assembly {
    QString sourcePath;
    QString format;  // "gltf", "obj", "stl", …
    QString units;   // "m", "mm", "LDU" or "unspecified"
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    std::vector<Geometry> geometries;
    std::vector<Part> parts;  // in the pre-order numbering of DESIGN.md §7
    std::vector<DroppedPart> dropped;
    QStringList warnings;
    InstancingStatistics instancing;
    // The largest erosion the import applied to geometries it closed (LDraw's volumetric repair),
    // in model units: parts that touch may be twice this apart, so contacts allow for it. Files
    // of projects whose LDraw parts were shown closed (before the closed copies) hold only this.
    double importErosion = 0;
};

gpu::BoundingBox worldBoundingBox(const Assembly& assembly, const Part& part);
gpu::BoundingBox worldBoundingBox(const Assembly& assembly);
std::size_t placedTriangleCount(const Assembly& assembly);

}  // namespace unbolt::model
