// The three sections of the project file (model, blocking data, document), each written and
// read with its content hash; project_file.cpp decides which a save rewrites.
#pragma once

#include "sqlite_database.h"
#include "unbolt/model/project_data.h"

#include <QJsonArray>

#include <optional>

namespace unbolt::model::sections {

// A section's contents do not match its checksum or do not fit the rest of the project.
struct DamagedSection {
    QString what;
};

// The project file's messages, in one translation context.
QString tr(const char* text);

// A step's key in the JSON settings: its sorted parts. Reading throws `damaged` for a part out
// of range or out of order.
QJsonArray stepKeyJson(const StepKey& key);
StepKey stepKeyFrom(const QJsonValue& parts, std::size_t partCount, const DamagedSection& damaged);

void createTables(sqlite::Database& db);
// Rewrites the meta table: schema_version, application and `extra` key/value pairs.
void writeMeta(sqlite::Database& db, const std::vector<std::pair<QString, QString>>& extra = {});
// -1 when the file has no schema_version.
int schemaVersion(sqlite::Database& db);
std::optional<QString> metaValue(sqlite::Database& db, const QString& key);
// The revision the file holds of a section, nullopt when it has none.
std::optional<QString> sectionRevision(sqlite::Database& db, const char* section);

void writeModel(sqlite::Database& db, const ProjectData& data);
// The store goes into rows of at most `storeChunkBytes` (one blob when it fits in one).
void writeBlocking(sqlite::Database& db, const ProjectData& data, std::size_t storeChunkBytes);
void writeDocument(sqlite::Database& db, const ProjectData& data);

// Readers throw DamagedSection (or SqliteFailure). readDocument needs the model read first.
void readModel(sqlite::Database& db, ProjectData& data);
void readBlocking(sqlite::Database& db, ProjectData& data);
void readDocument(sqlite::Database& db, ProjectData& data);

}  // namespace unbolt::model::sections
