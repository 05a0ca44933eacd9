// The .unbolt project file: save → reopen returns the same project; an ordinary save never
// rewrites the blocking store; Save As copies it; recovery files restore unsaved edits; newer,
// older, locked, read-only files and a disk that fills while saving fail with a clear message
// and leave the original file byte for byte as it was. (Truncated and flipped files:
// project_file_corruption_test.cpp, under AddressSanitizer.)
#include "project_fixtures.h"
#include "sqlite_fault_vfs.h"

#include "unbolt/model/project_file.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <unistd.h>

namespace unbolt::model {
namespace {

using test::fileBytes;

std::string failureOf(const std::function<void()>& action)
{
    try {
        action();
    } catch (const ProjectFileError& error) {
        return error.what();
    }
    return {};
}

bool contains(const std::string& text, const char* part)
{
    return text.find(part) != std::string::npos;
}

// Runs SQL on the file through a connection of its own.
void execute(const QString& path, const char* sql)
{
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.toUtf8().constData(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
}

std::int64_t rowCount(const QString& path, const char* table)
{
    sqlite3* db = nullptr;
    sqlite3_open(path.toUtf8().constData(), &db);
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db, (std::string("SELECT count(*) FROM ") + table).c_str(), -1, &statement, nullptr);
    const std::int64_t count = sqlite3_step(statement) == SQLITE_ROW ? sqlite3_column_int64(statement, 0) : -1;
    sqlite3_finalize(statement);
    sqlite3_close(db);
    return count;
}

// Blocking data that differs from the container's in every pair, to tell which store a file has.
BlockingData otherBlocking()
{
    BlockingData b = *test::preprocessedContainer().blocking;
    b.store = gpu::BlockingStore(b.store.partCount(), 3);
    b.store.finish();
    b.epsilon *= 2;
    return b;
}

TEST(ProjectFile, SaveAndReopenGiveTheSameProject)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("container.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
    // Saving again over the file updates it in place.
    ProjectData edited = original;
    edited.assembly.parts[2].name = QStringLiteral("renamed");
    edited.annotations.clear();
    edited.sequence.reset();
    saveProjectFile(path, edited);
    EXPECT_TRUE(sameProject(edited, readProjectFile(path)));
    // A project without blocking data or sequence.
    const ProjectData bare = test::exampleProject("press");
    saveProjectFile(path, bare);
    EXPECT_TRUE(sameProject(bare, readProjectFile(path)));
}

TEST(ProjectFile, AnErosionAfterAnInwardSimplificationIsKept)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.unbolt"));
    ProjectData original = test::richContainer();
    ASSERT_FALSE(original.blocking->geometryReports.empty());
    original.blocking->geometryReports[0].simplification = 0.25;  // how erodeGeometry rebuilds it
    writeProjectFile(path, original);
    const ProjectData reopened = readProjectFile(path);
    EXPECT_EQ(reopened.blocking->geometryReports[0].simplification, 0.25);
    EXPECT_TRUE(sameProject(original, reopened));
}

TEST(ProjectFile, AnOrdinarySaveKeepsTheStoredBlockingData)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    // Same revision, other contents: a save that rewrote the store would write these.
    ProjectData edited = original;
    edited.blocking = otherBlocking();
    edited.assembly.parts[0].name = QStringLiteral("edited");
    saveProjectFile(path, edited);
    ProjectData reopened = readProjectFile(path);
    EXPECT_EQ(reopened.assembly.parts[0].name, QStringLiteral("edited"));
    EXPECT_TRUE(sameBlocking(*reopened.blocking, *original.blocking));
    // A new preprocessing (new revision) is written.
    edited.blockingRevision = newRevision();
    saveProjectFile(path, edited);
    EXPECT_TRUE(sameProject(edited, readProjectFile(path)));
}

TEST(ProjectFile, SaveAsCopiesTheFileThroughTheBackupApi)
{
    QTemporaryDir dir;
    const QString source = dir.filePath(QStringLiteral("a.unbolt")), target = dir.filePath(QStringLiteral("b.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(source, original);
    const QByteArray sourceBytes = fileBytes(source);
    test::writeBytes(target, "an older file that Save As replaces");
    ProjectData edited = original;
    edited.blocking = otherBlocking();  // same revision: the copy keeps the file's store
    edited.partitions.clear();
    saveProjectFileAs(source, target, edited);
    const ProjectData copy = readProjectFile(target);
    EXPECT_TRUE(copy.partitions.empty());
    EXPECT_TRUE(sameBlocking(*copy.blocking, *original.blocking));
    EXPECT_EQ(fileBytes(source), sourceBytes);
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 2);  // no temporary left
}

TEST(ProjectFile, RecoveryHoldsTheEditsButNotTheBlockingData)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.unbolt"));
    const ProjectData saved = test::richContainer();
    writeProjectFile(path, saved);
    ProjectData edited = saved;
    edited.assembly.parts[1].name = QStringLiteral("unsaved edit");
    edited.annotations[{0}] = {QStringLiteral("t"), QStringLiteral("n")};
    const QString recovery = recoveryPathFor(path);
    writeRecoveryFile(recovery, path, edited);
    EXPECT_EQ(rowCount(recovery, "geometries"), 0);  // the meshes and the store stay in the project file
    EXPECT_EQ(rowCount(recovery, "blocking"), 0);
    RecoveredProject recovered = readRecoveryFile(recovery);
    EXPECT_EQ(recovered.basePath, path);
    EXPECT_TRUE(sameProject(edited, recovered.data));
    // A recovery file is not a project.
    EXPECT_TRUE(contains(failureOf([&] { readProjectFile(recovery); }), "recovery"));

    // A model imported since the save travels in the recovery file; blocking data computed
    // since then is not in either file.
    ProjectData replaced = test::exampleProject("press");
    replaced.blocking = saved.blocking;
    replaced.blockingRevision = newRevision();
    writeRecoveryFile(recovery, path, replaced);
    recovered = readRecoveryFile(recovery);
    replaced.blocking.reset();
    replaced.blockingRevision.clear();
    EXPECT_TRUE(sameProject(replaced, recovered.data));
    // A project never saved.
    const QString untitled = dir.filePath(QStringLiteral("untitled.recovery"));
    writeRecoveryFile(untitled, QString(), replaced);
    recovered = readRecoveryFile(untitled);
    EXPECT_TRUE(recovered.basePath.isEmpty());
    EXPECT_TRUE(sameProject(replaced, recovered.data));
}

TEST(ProjectFile, NewerAndOlderSchemaVersionsAreRefused)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("v.unbolt"));
    writeProjectFile(path, test::richContainer());
    execute(path, "UPDATE meta SET value = '99' WHERE key = 'schema_version'");
    std::string failure = failureOf([&] { readProjectFile(path); });
    EXPECT_TRUE(contains(failure, "newer")) << failure;
    EXPECT_TRUE(contains(failure, "99")) << failure;
    execute(path, "UPDATE meta SET value = '1' WHERE key = 'schema_version'");
    failure = failureOf([&] { readProjectFile(path); });
    EXPECT_TRUE(contains(failure, "older")) << failure;
}

// A store bigger than one chunk is saved in rows of its own and reopens exactly; an ordinary
// save keeps them; a store that fits in one chunk stays one blob in the blocking row.
TEST(ProjectFile, AStoreBiggerThanOneChunkSavesInRowsAndReopensExactly)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("chunked.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original, 256);
    EXPECT_GT(rowCount(path, "blocking_chunks"), 2);
    ProjectData reopened = readProjectFile(path);
    EXPECT_TRUE(sameProject(original, reopened));
    EXPECT_TRUE(reopened.blocking->store == original.blocking->store);
    reopened.assembly.parts[1].name = QStringLiteral("edited");
    saveProjectFile(path, reopened);
    const ProjectData saved = readProjectFile(path);
    EXPECT_TRUE(sameProject(reopened, saved));
    EXPECT_TRUE(saved.blocking->store == original.blocking->store);
    writeProjectFile(path, original);
    EXPECT_EQ(rowCount(path, "blocking_chunks"), 0);
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
}

// A missing, cut or overwritten chunk, or a missing chunk table, is a damaged section.
TEST(ProjectFile, DamagedChunksAreReportedAsADamagedProject)
{
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("good.unbolt"));
    writeProjectFile(good, test::richContainer(), 256);
    const QByteArray bytes = fileBytes(good);
    const QString path = dir.filePath(QStringLiteral("damaged.unbolt"));
    for (const char* damage :
         {"DELETE FROM blocking_chunks WHERE id = 1",
          "DELETE FROM blocking_chunks WHERE id = (SELECT max(id) FROM blocking_chunks)",
          "UPDATE blocking_chunks SET bytes = substr(bytes, 1, 100) WHERE id = 1",
          "UPDATE blocking_chunks SET bytes = zeroblob(length(bytes)) WHERE id = 2",
          "UPDATE blocking_chunks SET bytes = zeroblob(0) WHERE id = 0", "DROP TABLE blocking_chunks"}) {
        test::writeBytes(path, bytes);
        execute(path, damage);
        const std::string failure = failureOf([&] { readProjectFile(path); });
        EXPECT_TRUE(contains(failure, "damaged project")) << damage << ": " << failure;
    }
}

// Files of schema version 2 (the store always one blob, no chunk table) still open; saving
// over one writes the current version.
TEST(ProjectFile, SchemaVersion2FilesStillOpen)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("v2.unbolt"));
    ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    execute(path, "DROP TABLE blocking_chunks");
    execute(path, "UPDATE meta SET value = '2' WHERE key = 'schema_version'");
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
    original.assembly.parts[0].name = QStringLiteral("saved by this version");
    saveProjectFile(path, original);
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
    EXPECT_EQ(rowCount(path, "blocking_chunks"), 0);
}

TEST(ProjectFile, MissingAndForeignFiles)
{
    EXPECT_TRUE(contains(failureOf([] { readProjectFile(QStringLiteral("/no/such/file.unbolt")); }), "no such file"));
    QTemporaryDir dir;
    const QString text = dir.filePath(QStringLiteral("text.unbolt"));
    test::writeBytes(text, "just text");
    EXPECT_TRUE(contains(failureOf([&] { readProjectFile(text); }), "not an Unbolt project"));
    const QString other = dir.filePath(QStringLiteral("other.unbolt"));
    execute(other, "CREATE TABLE t (x)");
    EXPECT_TRUE(contains(failureOf([&] { readProjectFile(other); }), "not an Unbolt project"));
}

TEST(ProjectFile, ALockedFileIsReportedAndLeftAlone)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("locked.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    sqlite3* other = nullptr;
    ASSERT_EQ(sqlite3_open(path.toUtf8().constData(), &other), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(other, "BEGIN EXCLUSIVE; UPDATE meta SET value = value WHERE key = 'application'", nullptr,
                           nullptr, nullptr),
              SQLITE_OK);
    const std::string read = failureOf([&] { readProjectFile(path); });
    EXPECT_TRUE(contains(read, "locked")) << read;
    ProjectData edited = original;
    edited.assembly.parts[0].name = QStringLiteral("x");
    const std::string save = failureOf([&] { saveProjectFile(path, edited); });
    EXPECT_TRUE(contains(save, "locked")) << save;
    sqlite3_exec(other, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_close(other);
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
}

TEST(ProjectFile, AReadOnlyFileIsReportedAndLeftAlone)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ro.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    const QByteArray before = fileBytes(path);
    ProjectData edited = original;
    edited.assembly.parts[0].name = QStringLiteral("x");
    {
        test::FaultVfs vfs;  // as SQLite opens a write-protected file (chmod does not stop root)
        vfs.openReadOnly(path);
        const std::string failure = failureOf([&] { saveProjectFile(path, edited); });
        EXPECT_TRUE(contains(failure, "read-only")) << failure;
    }
    EXPECT_EQ(fileBytes(path), before);
    if (geteuid() != 0) {
        QFile::setPermissions(path, QFile::ReadOwner);
        const std::string failure = failureOf([&] { saveProjectFile(path, edited); });
        EXPECT_TRUE(contains(failure, "read-only")) << failure;
        EXPECT_EQ(fileBytes(path), before);
        EXPECT_TRUE(sameProject(original, readProjectFile(path)));  // reading needs no write access
    }
}

TEST(ProjectFile, ADiskThatFillsWhileSavingLeavesTheFileAsItWas)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("full.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    const QByteArray before = fileBytes(path);
    ProjectData edited = original;
    edited.blockingRevision = newRevision();  // the store is written again: the file must grow
    edited.assembly.parts[0].name = QStringLiteral("x");
    for (const std::int64_t budget : std::vector<std::int64_t>{0, 512, 4096, 20000, before.size() / 2}) {
        test::FaultVfs vfs;
        vfs.limitGrowth(budget);
        const std::string inPlace = failureOf([&] { saveProjectFile(path, edited); });
        EXPECT_TRUE(contains(inPlace, "disk is full")) << budget << ": " << inPlace;
        EXPECT_EQ(fileBytes(path), before) << budget;
        vfs.limitGrowth(budget);
        const QString copy = dir.filePath(QStringLiteral("copy.unbolt"));
        const std::string saveAs = failureOf([&] { saveProjectFileAs(path, copy, edited); });
        EXPECT_TRUE(contains(saveAs, "disk is full")) << budget << ": " << saveAs;
        EXPECT_FALSE(QFile::exists(copy));
        EXPECT_EQ(fileBytes(path), before);
    }
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);  // nothing half-written
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
    // With room again the same save succeeds.
    saveProjectFile(path, edited);
    EXPECT_TRUE(sameProject(edited, readProjectFile(path)));
}

}  // namespace
}  // namespace unbolt::model
