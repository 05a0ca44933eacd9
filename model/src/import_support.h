// What the mesh importer (assimp) and the B-rep importer (Open CASCADE) share: splitting
// placements into rigid motions, preparing a part's triangles as a geometry, and the checks
// and naming every import ends with.
#pragma once

#include "unbolt/model/assembly.h"
#include "unbolt/model/assembly_import.h"

#include <Eigen/Core>
#include <QString>

namespace unbolt::model::detail {

// tr() in the importers' translation context (`n` for %n plurals).
QString importTr(const char* text, const char* disambiguation = nullptr, int n = -1);

// Splits a world matrix into a rigid motion and the scale/shear (and reflection) that is folded
// into the geometry: A = R S with R proper (polar decomposition).
void splitRigid(const Eigen::Matrix4d& world, RigidTransform& rigid, Eigen::Matrix3d& shape);

// Applies `shape` to the vertices, reversing the triangles where it mirrors.
void applyShape(gpu::TriangleMesh& mesh, const Eigen::Matrix3d& shape);

// Prepares `mesh` into `geometry` (weld, orient, classify); returns why it cannot be a part's
// geometry (no triangles, non-finite coordinates, zero area), or an empty string.
QString prepareGeometry(gpu::TriangleMesh mesh, Geometry& geometry);

// The end of every import: refuses too many placed triangles and an assembly without parts
// (ImportError), names parts uniquely, merges identical geometries when asked, warns about
// open geometries and reports progress 1.
void finishImport(Assembly& assembly, const QString& path, const ImportOptions& options);

}  // namespace unbolt::model::detail
