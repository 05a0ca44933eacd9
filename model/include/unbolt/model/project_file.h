// The .unbolt project file (DESIGN.md §6): one SQLite database holding the meshes, parts and
// the blocking data, with a schema_version. Every blob carries a checksum, so damage is
// reported rather than read as data. (The undoable document of issue 11 builds on this.)
#pragma once

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/model/assembly.h"

#include <QString>

#include <optional>
#include <stdexcept>

namespace unbolt::model {

inline constexpr int kProjectSchemaVersion = 1;

// A file that cannot be read or written; what() is one sentence naming the problem.
class ProjectFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// What preprocessing produced, as far as planning and queries need it.
struct BlockingData {
    double epsilon = 0;
    double contactDelta = 0;
    int broadResolution = 0;
    int denseResolution = 0;  // r_d of the dense cones
    double coneAngle = 0;     // α in radians
    int dualMidpoints = 0;    // N; 0: dual sampling off
    bool catalog = true;
    bool filter = true;
    gpu::PreprocessStatistics statistics;
    gpu::BlockingStore store;
    gpu::ContactGraph contacts;
    std::vector<gpu::OverlapReport> overlaps;
    std::vector<gpu::GeometryReport> geometryReports;
};

BlockingData blockingData(const gpu::BlockingModel& model);

struct ProjectContents {
    Assembly assembly;
    std::optional<BlockingData> blocking;
};

// Writes atomically: a temporary file beside `path`, renamed over it only when complete.
void writeProjectFile(const QString& path, const ProjectContents& contents);
ProjectContents readProjectFile(const QString& path);

}  // namespace unbolt::model
