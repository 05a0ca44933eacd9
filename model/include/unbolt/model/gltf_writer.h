// Writes an assembly as glTF 2.0 (.glb binary, or .gltf with its buffer embedded), keeping
// shared geometry as shared glTF meshes so instancing survives a round trip.
#pragma once

#include "unbolt/model/assembly.h"

#include <stdexcept>

namespace unbolt::model {

class ExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws ExportError when the file cannot be written; an existing file is replaced atomically.
void writeGltf(const Assembly& assembly, const QString& path);

}  // namespace unbolt::model
