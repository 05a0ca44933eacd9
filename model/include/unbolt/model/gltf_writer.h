// Writes an assembly as glTF 2.0 (.glb binary, or .gltf with its buffer embedded), keeping
// shared geometry as shared glTF meshes so instancing survives a round trip; and the same with
// the sequence as one animation that any glTF viewer plays: each moving part's node gets a
// translation channel (LINEAR) along its paths, and a scale channel (STEP) that hides it while it
// is out of the picture (removed, or not yet assembled).
#pragma once

#include "unbolt/model/assembly.h"
#include "unbolt/model/step_presentation.h"

#include <stdexcept>

namespace unbolt::model {

class ExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws ExportError when the file cannot be written; an existing file is replaced atomically.
void writeGltf(const Assembly& assembly, const QString& path);

// Timing of the animation: each step moves for `motionSeconds`, then holds for `pauseSeconds`.
struct GltfAnimationTiming {
    double motionSeconds = 1.0;
    double pauseSeconds = 0.4;
};
// The assembly with the presentation's steps as the animation "sequence" (disassembly or
// assembly, as the presentation's order).
void writeAnimatedGltf(const Assembly& assembly, const StepPresentation& presentation, const QString& path,
                       GltfAnimationTiming timing = {});

}  // namespace unbolt::model
