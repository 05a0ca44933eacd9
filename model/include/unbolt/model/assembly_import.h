// Importing mesh files (glTF, OBJ, STL, PLY, DAE, 3MF, FBX, 3DS) through assimp into an Assembly.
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
    // Progress in [0, 1]; returning false cancels the import (ImportError "cancelled").
    std::function<bool(double)> progress;
};

// Throws ImportError when nothing can be imported; parts that fail are listed in `dropped`.
Assembly importAssembly(const QString& path, const ImportOptions& options = {});

// The file name suffixes importAssembly() reads, lower case without dots.
QStringList importableSuffixes();

}  // namespace unbolt::model
