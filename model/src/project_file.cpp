// Saving, Save As, reading and recovery of .unbolt files (see project_file.h).
#include "unbolt/model/project_file.h"

#include "project_file_sections.h"

#include <sqlite3.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QUuid>

#include <filesystem>
#include <system_error>

namespace unbolt::model {
namespace {

using sqlite::Database;
using sqlite::OpenMode;
using sqlite::SqliteFailure;

using sections::tr;

[[noreturn]] void saveFailed(const QString& path, const SqliteFailure& failure)
{
    QString reason;
    switch (failure.code) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        reason = tr("the file is locked by another program");
        break;
    case SQLITE_READONLY:
    case SQLITE_PERM:
    case SQLITE_CANTOPEN:
    case SQLITE_AUTH:
        reason = tr("the file or its folder is read-only");
        break;
    case SQLITE_FULL:
        reason = tr("the disk is full");
        break;
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
        reason = tr("the existing file is damaged");
        break;
    default:
        reason = failure.message;
    }
    throw ProjectFileError(tr("%1: cannot save: %2; the file was left as it was").arg(path, reason).toStdString());
}

[[noreturn]] void readFailed(const QString& path, const SqliteFailure& failure)
{
    switch (failure.code) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        throw ProjectFileError(tr("%1: cannot open: the file is locked by another program").arg(path).toStdString());
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
    case SQLITE_FORMAT:
    case SQLITE_RANGE:
    case SQLITE_MISMATCH:
    case SQLITE_TOOBIG:
        throw ProjectFileError(tr("%1: damaged project (the database is damaged)").arg(path).toStdString());
    default:
        throw ProjectFileError(tr("%1: cannot open (%2)").arg(path, failure.message).toStdString());
    }
}

[[noreturn]] void damaged(const QString& path, const QString& what)
{
    throw ProjectFileError(tr("%1: damaged project (%2)").arg(path, what).toStdString());
}

void checkReadable(const QString& path)
{
    const QFileInfo file(path);
    if (!file.exists())
        throw ProjectFileError(tr("%1: no such file").arg(path).toStdString());
    if (!file.isFile() || !file.isReadable())
        throw ProjectFileError(tr("%1: not a readable file").arg(path).toStdString());
    QFile header(path);
    if (!header.open(QIODevice::ReadOnly) || !header.read(16).startsWith("SQLite format 3"))
        throw ProjectFileError(tr("%1: not an Unbolt project (no SQLite header)").arg(path).toStdString());
}

// Refuses files of another schema version with a sentence that says which is newer.
void checkVersion(Database& db, const QString& path)
{
    const int version = sections::schemaVersion(db);
    if (version < 0)
        throw ProjectFileError(tr("%1: not an Unbolt project (no schema version)").arg(path).toStdString());
    if (version > kProjectSchemaVersion)
        throw ProjectFileError(tr("%1: made by a newer Unbolt (schema version %2; this version reads up to %3)")
                                   .arg(path)
                                   .arg(version)
                                   .arg(kProjectSchemaVersion)
                                   .toStdString());
    if (version < kOldestReadableSchemaVersion)
        throw ProjectFileError(tr("%1: made by an older Unbolt (schema version %2; this version reads %3): "
                                  "preprocess the model again")
                                   .arg(path)
                                   .arg(version)
                                   .arg(kOldestReadableSchemaVersion)
                                   .toStdString());
}

QString temporaryBeside(const QString& path)
{
    const QFileInfo target(path);
    return target.absoluteDir().filePath(
        QStringLiteral(".%1.%2.tmp").arg(target.fileName(), QUuid::createUuid().toString(QUuid::Id128)));
}

// Renames `from` over `to` in one step (POSIX rename replaces the target atomically).
void replaceFile(const QString& from, const QString& to)
{
    std::error_code error;
    std::filesystem::rename(from.toStdString(), to.toStdString(), error);
    if (error) {
        QFile::remove(from);
        throw ProjectFileError(tr("%1: cannot save: cannot replace the file (%2); the file was left as it was")
                                   .arg(to, QString::fromStdString(error.message()))
                                   .toStdString());
    }
}

// Runs `write` in one transaction (SQLite's atomic commit), rolled back if anything throws.
template <typename Write>
void inTransaction(Database& db, Write write)
{
    db.exec("BEGIN IMMEDIATE");
    try {
        sections::createTables(db);
        write();
        db.exec("COMMIT");
    } catch (...) {
        sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

enum class Rewrite { Changed, All };

// Writes `data` into the open database: the document always, the model and the blocking data
// when `rewrite` is All or their revision in the file differs.
void saveInto(Database& db, const ProjectData& data, Rewrite rewrite, std::size_t storeChunkBytes = kStoreChunkBytes)
{
    inTransaction(db, [&] {
        sections::writeMeta(db);
        const bool all = rewrite == Rewrite::All;
        if (all || sections::sectionRevision(db, "model") != data.modelRevision)
            sections::writeModel(db, data);
        const QString blockingRevision = data.blocking ? data.blockingRevision : QString();
        if (all || sections::sectionRevision(db, "blocking") != blockingRevision)
            sections::writeBlocking(db, data, storeChunkBytes);
        sections::writeDocument(db, data);
    });
}

// Writes a whole new database at a temporary path beside `path` and renames it over `path`;
// `prepare` may fill the new database first (Save As copies the old file into it).
template <typename Prepare>
void writeBeside(const QString& path, bool bigPages, Prepare prepare)
{
    const QString temporary = temporaryBeside(path);
    try {
        {
            Database db(temporary, OpenMode::Create);
            if (bigPages)
                db.exec("PRAGMA page_size = 65536");
            prepare(db);
        }
    } catch (const SqliteFailure& failure) {
        QFile::remove(temporary);
        QFile::remove(temporary + QStringLiteral("-journal"));
        saveFailed(path, failure);
    } catch (...) {
        QFile::remove(temporary);
        QFile::remove(temporary + QStringLiteral("-journal"));
        throw;
    }
    replaceFile(temporary, path);
}

// Big pages for big blobs: a large store or mesh set then reads through short overflow chains
// (a third faster to reopen); small projects and recovery files keep SQLite's 4 KiB pages.
bool wantsBigPages(const ProjectData& data)
{
    std::size_t bytes = data.blocking ? data.blocking->store.byteSize() : 0;
    for (const Geometry& g : data.assembly.geometries)
        bytes += g.mesh.vertices.size() * sizeof(Eigen::Vector3d) + g.mesh.triangles.size() * sizeof(gpu::Triangle);
    return bytes > (std::size_t(16) << 20);
}

// A file at `path` that this version can update in place. A file that another program holds
// locked throws SqliteFailure: it must not be replaced behind that program's back either.
bool updatableProject(const QString& path)
{
    if (!QFileInfo(path).isFile())
        return false;
    try {
        checkReadable(path);
        Database db(path, OpenMode::ReadOnly);
        return sections::schemaVersion(db) == kProjectSchemaVersion;
    } catch (const SqliteFailure& failure) {
        if (failure.code == SQLITE_BUSY || failure.code == SQLITE_LOCKED)
            throw;
        return false;
    } catch (const ProjectFileError&) {
        return false;
    }
}

// updatableProject() for a save: a locked file is a failed save.
bool updatableForSave(const QString& path)
{
    try {
        return updatableProject(path);
    } catch (const SqliteFailure& failure) {
        saveFailed(path, failure);
    }
}

}  // namespace

ProjectData readProjectFile(const QString& path)
{
    checkReadable(path);
    try {
        // No PRAGMA quick_check (a quarter of a second on a big project): every section's
        // checksum covers all its rows, and SQLite reports the damage it meets while reading.
        Database db(path, OpenMode::ReadOnly);
        checkVersion(db, path);
        if (sections::metaValue(db, QStringLiteral("recovery_base")))
            damaged(path, tr("this is a recovery file, not a project"));
        ProjectData data;
        sections::readModel(db, data);
        sections::readBlocking(db, data);
        sections::readDocument(db, data);
        return data;
    } catch (const SqliteFailure& failure) {
        readFailed(path, failure);
    } catch (const sections::DamagedSection& damage) {
        damaged(path, damage.what);
    }
}

void writeProjectFile(const QString& path, const ProjectData& data, std::size_t storeChunkBytes)
{
    writeBeside(path, wantsBigPages(data), [&](Database& db) { saveInto(db, data, Rewrite::All, storeChunkBytes); });
}

void saveProjectFile(const QString& path, const ProjectData& data)
{
    if (!updatableForSave(path)) {
        if (QFileInfo::exists(path) && !QFileInfo(path).isWritable())
            saveFailed(path, {SQLITE_READONLY, {}});
        writeProjectFile(path, data);
        return;
    }
    try {
        Database db(path, OpenMode::ReadWrite);
        saveInto(db, data, Rewrite::Changed);
    } catch (const SqliteFailure& failure) {
        saveFailed(path, failure);
    }
}

void saveProjectFileAs(const QString& source, const QString& target, const ProjectData& data)
{
    if (QFileInfo(source).absoluteFilePath() == QFileInfo(target).absoluteFilePath()) {
        saveProjectFile(target, data);
        return;
    }
    updatableForSave(target);  // refuses to replace a locked target
    if (!updatableForSave(source)) {
        writeProjectFile(target, data);
        return;
    }
    writeBeside(target, false, [&](Database& db) {  // the backup copies the source's page size
        Database from(source, OpenMode::ReadOnly);
        db.copyFrom(from);
        saveInto(db, data, Rewrite::Changed);
    });
}

QString recoveryPathFor(const QString& projectPath)
{
    const QFileInfo file(projectPath);
    return file.absoluteDir().filePath(QStringLiteral(".%1.recovery").arg(file.fileName()));
}

void writeRecoveryFile(const QString& recoveryPath, const QString& basePath, const ProjectData& data)
{
    // The model goes into the recovery file only when the base file does not hold it.
    bool baseHoldsModel = false;
    if (!basePath.isEmpty() && updatableForSave(basePath)) {
        try {
            Database base(basePath, OpenMode::ReadOnly);
            baseHoldsModel = sections::sectionRevision(base, "model") == data.modelRevision;
        } catch (const SqliteFailure&) {
        }
    }
    const std::vector<std::pair<QString, QString>> meta{
        {QStringLiteral("recovery_base"), basePath},
        {QStringLiteral("recovery_model_revision"), data.modelRevision},
        {QStringLiteral("recovery_blocking_revision"), data.blocking ? data.blockingRevision : QString()}};
    writeBeside(recoveryPath, false, [&](Database& db) {
        inTransaction(db, [&] {
            sections::writeMeta(db, meta);
            if (!baseHoldsModel)
                sections::writeModel(db, data);
            sections::writeDocument(db, data);
        });
    });
}

RecoveredProject readRecoveryFile(const QString& recoveryPath)
{
    checkReadable(recoveryPath);
    RecoveredProject recovered;
    try {
        Database db(recoveryPath, OpenMode::ReadOnly);
        checkVersion(db, recoveryPath);
        const std::optional<QString> base = sections::metaValue(db, QStringLiteral("recovery_base"));
        if (!base)
            damaged(recoveryPath, tr("not a recovery file"));
        recovered.basePath = *base;
        const QString modelRevision =
            sections::metaValue(db, QStringLiteral("recovery_model_revision")).value_or(QString());
        const QString blockingRevision =
            sections::metaValue(db, QStringLiteral("recovery_blocking_revision")).value_or(QString());
        ProjectData& data = recovered.data;
        if (!recovered.basePath.isEmpty() && QFileInfo::exists(recovered.basePath))
            data = readProjectFile(recovered.basePath);
        const bool modelInRecovery = sections::sectionRevision(db, "model").has_value();
        if (modelInRecovery)
            sections::readModel(db, data);
        else if (data.modelRevision != modelRevision)
            damaged(recoveryPath, tr("its project file %1 holds another model").arg(recovered.basePath));
        // The blocking data of the base file still applies only if it is the one the edits had.
        if (blockingRevision.isEmpty() || data.blockingRevision != blockingRevision ||
            data.modelRevision != modelRevision) {
            data.blocking.reset();
            data.blockingRevision.clear();
        }
        sections::readDocument(db, data);
    } catch (const SqliteFailure& failure) {
        readFailed(recoveryPath, failure);
    } catch (const sections::DamagedSection& damage) {
        damaged(recoveryPath, damage.what);
    }
    return recovered;
}

}  // namespace unbolt::model
