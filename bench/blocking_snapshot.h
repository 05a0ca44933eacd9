// What planning needs of a preprocessing, in a file of the benchmarks' own (not a project
// file: that needs Qt, which the GPU machine lacks): the store, the contacts, the geometry
// reports and the settings. `unbolt-bench plan` caches preprocessing in these, and the GPU
// machine hands its stores back to a small CPU in them.
#pragma once

#include "unbolt/gpu/blocking_engine.h"

#include <string>
#include <vector>

namespace unbolt::bench {

// Writes the parts of `model` planning reads; throws std::runtime_error when it cannot.
void writeBlockingSnapshot(const std::string& path, const gpu::BlockingModel& model);
// Reads them back into an otherwise empty model (no geometries, catalog or statistics but the
// preprocessing time); throws std::runtime_error (or gpu::StoreFormatError) on a bad file.
gpu::BlockingModel readBlockingSnapshot(const std::string& path);

// The prepared (eroded) geometries of `scene` as preprocessing left them, from a snapshot's
// geometry reports: what the validator and on-demand sampling need besides the store.
std::vector<gpu::PreparedGeometry> preparedGeometries(const gpu::Scene& scene,
                                                      const std::vector<gpu::GeometryReport>& reports);

// A scene (geometries and placed parts) in a file of the benchmarks' own, so that models only
// the full build can import (LDraw, glTF) can be preprocessed on the GPU machine.
void writeSceneFile(const std::string& path, const gpu::Scene& scene);
gpu::Scene readSceneFile(const std::string& path);

}  // namespace unbolt::bench
