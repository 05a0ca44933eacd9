// What planning needs of a preprocessing, in a file of the benchmarks' own (not a project
// file: that needs Qt, which the GPU machine lacks): the store, the contacts, the geometry
// reports and the settings. `unbolt-bench plan` caches preprocessing in these, and the GPU
// machine hands its stores back to a small CPU in them.
#pragma once

#include "unbolt/gpu/blocking_engine.h"

#include <optional>
#include <string>
#include <vector>

namespace unbolt::bench {

// Writes the parts of `model` planning reads; throws std::runtime_error when it cannot.
void writeBlockingSnapshot(const std::string& path, const gpu::BlockingModel& model);
// Reads them back into an otherwise empty model (no geometries, catalog or statistics but the
// preprocessing time); throws std::runtime_error (or gpu::StoreFormatError) on a bad file.
gpu::BlockingModel readBlockingSnapshot(const std::string& path);

// A scene (geometries, which of them are already eroded, and placed parts) and the contact
// tolerance its model asks for, in a file of the benchmarks' own, so that models only the full
// build can import (LDraw, glTF) can be preprocessed on the GPU machine exactly as here.
struct SceneFile {
    gpu::Scene scene;
    std::optional<double> contactDelta;  // none: the engine's default
};
void writeSceneFile(const std::string& path, const SceneFile& file);
// Throws std::runtime_error on a bad file, and on one of an older version (they lack what the
// engine needs to reproduce the model's preprocessing).
SceneFile readSceneFile(const std::string& path);

}  // namespace unbolt::bench
