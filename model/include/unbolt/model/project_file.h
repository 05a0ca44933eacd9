// The .unbolt project file (DESIGN.md §6): one SQLite database holding everything a project is
// (meshes as blobs, parts, partitions, constraints, settings, the blocking store, the sequence
// and the step notes) with a schema_version. It is kept in three sections, each with its own
// revision and content checksum: the model (meshes, written once per import), the blocking
// data (written once per preprocessing, never rewritten by an ordinary save) and the document
// (everything the user edits, rewritten by every save).
#pragma once

#include "unbolt/model/project_data.h"

#include <QString>

#include <cstddef>
#include <stdexcept>

namespace unbolt::model {

// 1: issue 7 (assembly and blocking data only); 2: sections, the document and recovery files;
// 3: a blocking store bigger than one chunk in rows of its own (version 2 files still open);
// 4: closed copies of open geometries for blocking (older files open without them).
inline constexpr int kProjectSchemaVersion = 4;
inline constexpr int kOldestReadableSchemaVersion = 2;

// The most bytes of the blocking store in one row: SQLite refuses blobs over 1 GB, and a row is
// held in memory while it is written.
inline constexpr std::size_t kStoreChunkBytes = std::size_t(64) << 20;

// A file that cannot be read or written; what() is one sentence naming the file and the problem.
class ProjectFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

ProjectData readProjectFile(const QString& path);

// Saves `data` at `path` in one SQLite transaction. An existing project there is updated in
// place: the document is rewritten, the meshes and the blocking store only when their revision
// differs from the file's. Otherwise a new file is written beside `path` and renamed over it.
// On failure (locked, read-only, disk full) the file at `path` is left as it was.
void saveProjectFile(const QString& path, const ProjectData& data);

// Save As: copies `source` (the project's current file) through SQLite's backup API into a
// temporary file beside `target`, saves `data` into that copy and renames it over `target`,
// so the blocking store is copied page by page rather than encoded again.
void saveProjectFileAs(const QString& source, const QString& target, const ProjectData& data);

// Always writes a complete new file (a temporary beside `path`, renamed over it).
// `storeChunkBytes` is for tests (a small store in many rows).
void writeProjectFile(const QString& path, const ProjectData& data, std::size_t storeChunkBytes = kStoreChunkBytes);

// The recovery database of a project file: "<dir>/.<name>.recovery".
QString recoveryPathFor(const QString& projectPath);

// Writes the edits of `data` that `basePath` (the project's file, or empty for a project never
// saved) does not hold: the document always, the meshes only when the model changed since the
// file was saved, the blocking data never.
void writeRecoveryFile(const QString& recoveryPath, const QString& basePath, const ProjectData& data);

// What a recovery file restores: the base file with the recovered edits applied. Blocking data
// computed after the last save is not in either file, so the result then has none.
struct RecoveredProject {
    QString basePath;  // the file the edits belong to; empty for a project never saved
    ProjectData data;
};
RecoveredProject readRecoveryFile(const QString& recoveryPath);

}  // namespace unbolt::model
