// Importing mesh files (glTF, OBJ, STL, PLY, DAE, 3MF, FBX, 3DS) through assimp, B-rep files
// (STEP, IGES, BREP) through Open CASCADE where the build has it, and LDraw models (LDR, MPD,
// DAT) with their own reader, into an Assembly.
#pragma once

#include "unbolt/model/assembly.h"

#include <QString>

#include <functional>
#include <stdexcept>

namespace unbolt::model {

// A file that cannot be imported at all; what() is one sentence naming the problem.
class ImportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ImportOptions {
    // Files with more triangles than this are refused before any geometry is prepared.
    std::size_t maximumTriangles = 50'000'000;
    // Merge geometries that are equal up to a rigid motion (for files without instancing).
    bool detectIdenticalGeometries = true;
    // Tessellation of B-rep files (STEP, IGES, BREP), each shape once. The linear deflection is
    // the largest distance between a triangle and its surface, in model units; 0 takes
    // relativeDeflection times the diagonal of the part's bounding box. The angular deflection
    // (radians) bounds the angle between neighbouring triangles of a curved face.
    double linearDeflection = 0;
    double relativeDeflection = 0.002;
    double angularDeflection = 0.35;
    // Worker threads that tessellate; 0: one per core.
    int threads = 0;
    // LDraw: the library folder (with parts/, p/, models/) where parts not embedded in the model
    // are looked up; empty: only the model's own and neighbouring files.
    QString ldrawLibrary;
    // LDraw parts that welding does not close get a closed copy for blocking from a volumetric
    // repair (OpenVDB builds; the shown mesh stays the welded faces): voxel edge in LDU, the
    // remeshing's adaptivity in [0, 1], and the erosion done in the volume (LDU) beyond the
    // remeshing's error (a voxel, which the closing adds so that a stud and the socket it fits in
    // do not overlap): the engine's per-vertex offset folds on remeshed surfaces, so these copies
    // come eroded (Geometry::closingErosion; the engine does not erode them again) and contacts
    // allow for twice it.
    bool volumetricRepair = true;
    double repairVoxelSize = 0.5;
    double repairAdaptivity = 0.5;
    double repairErosion = 0.1;
    // The closed copy is then simplified inward by this error bound in voxels (0: not at all):
    // the repair tiles flat faces with one quad per voxel, and the engine's work grows with the
    // product of two parts' feature counts. The copy only shrinks (inward_simplification.h).
    double repairSimplificationVoxels = 2.0;
    // Open geometries of the other formats (glTF, OBJ, STL, STEP, …) get a closed copy for the
    // blocking engine only (OpenVDB builds; the shown mesh stays as imported), where one within
    // the fidelity bound of open_part_closing.h exists: the engine otherwise keeps every feature
    // pair touching an open edge, which takes hours on big CAD parts.
    bool closeOpenParts = true;
    // Progress in [0, 1]; returning false cancels the import (ImportError "cancelled").
    std::function<bool(double)> progress;
};

// Throws ImportError when nothing can be imported; parts that fail are listed in `dropped`.
Assembly importAssembly(const QString& path, const ImportOptions& options = {});

// The file name suffixes importAssembly() reads, lower case without dots.
QStringList importableSuffixes();

// Whether this build reads STEP, IGES and BREP files (built with Open CASCADE).
bool cadImportAvailable();

// Whether this build closes open LDraw parts volumetrically (built with OpenVDB).
bool volumetricRepairAvailable();

}  // namespace unbolt::model
