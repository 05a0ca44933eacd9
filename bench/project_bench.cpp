// unbolt-bench project: saving and reopening a preprocessed project (DESIGN.md §6, §8: reopen a
// preprocessed 4,193-part project in ≤ 2 s). The tower example is preprocessed with the
// settings given (defaults: broad off and small dense and dual samples, which a 2-core machine
// manages in minutes; the paper's parameters are --dense 255 --dual 9), then saved, edited and
// saved again in place, saved as a copy, autosaved, and reopened.
#include "bench_table.h"

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/contact_serialization.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/model/project_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <cstdio>
#include <cstdlib>

namespace unbolt::bench {
namespace {

void usage()
{
    std::fprintf(stderr, "unbolt-bench project [--levels L] [--bays B] [--broad R|off] [--dense R] [--dual N|off]\n"
                         "                     [--keep DIR] [--from FILE] | --reopen FILE\n"
                         "Defaults: the 4,193-part tower (levels 10, bays 32), broad off, dense 9, dual 4.\n");
}

std::string megabytes(qint64 bytes)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MB", double(bytes) / 1e6);
    return text;
}

void generateAndPreprocess(model::ProjectData& data, const examples::Parameters& tower,
                           const model::PreprocessingSettings& settings, Table& table)
{
    Stopwatch generateWatch;
    data.assembly = model::assemblyFromExample(examples::generate("tower", tower));
    data.modelRevision = model::newRevision();
    data.preprocessing = settings;
    table.addRow({"generate + prepare meshes", formatSeconds(generateWatch.seconds()), "",
                  std::to_string(data.assembly.parts.size()) + " parts, " +
                      formatCount(double(model::placedTriangleCount(data.assembly))) + " triangles"});
    Stopwatch preprocessWatch;
    data.blocking =
        model::blockingData(gpu::preprocess(model::blockingScene(data.assembly), settings.blockingSettings()));
    data.blockingRevision = model::newRevision();
    table.addRow({"preprocess (" + std::string(gpu::backendName(data.blocking->statistics.backend)) + ")",
                  formatSeconds(preprocessWatch.seconds()), "", ""});
}

int failed(const model::ProjectFileError& error)
{
    std::fprintf(stderr, "unbolt-bench project: %s\n", error.what());
    return 1;
}

int printed(const Table& table)
{
    std::printf("%s", table.toString().c_str());
    std::printf("peak memory %s MiB\n", formatCount(peakMemoryMiB()).c_str());
    return 0;
}

// Reopens `path` and breaks the time down: the store and the contacts decoded alone (from
// their bytes in memory), the rest (SQLite reads, checksums, meshes, document) by difference.
int reopenOnly(const QString& path)
{
    Table table({"step", "time", "file", "notes"});
    try {
        Stopwatch watch;
        const model::ProjectData data = model::readProjectFile(path);
        const double total = watch.seconds();
        table.addRow({"reopen", formatSeconds(total), megabytes(QFileInfo(path).size()),
                      std::to_string(data.assembly.parts.size()) + " parts" +
                          (total <= 2 ? ", target <= 2 s met" : ", target <= 2 s MISSED")});
        if (data.blocking) {
            const std::vector<std::uint8_t> store = data.blocking->store.serialize();
            Stopwatch storeWatch;
            const gpu::BlockingStore decoded = gpu::BlockingStore::deserialize(store);
            const double storeSeconds = storeWatch.seconds();
            const std::vector<std::uint8_t> contacts = gpu::serializeContacts(data.blocking->contacts);
            Stopwatch contactsWatch;
            const gpu::ContactGraph graph = gpu::deserializeContacts(contacts);
            const double contactsSeconds = contactsWatch.seconds();
            table.addRow({"  the store decoded alone", formatSeconds(storeSeconds), megabytes(qint64(store.size())),
                          std::to_string(decoded.storedDirectedPairs()) + " directed pairs, " +
                              megabytes(qint64(decoded.byteSize())) + " in memory"});
            table.addRow({"  the contacts decoded alone", formatSeconds(contactsSeconds),
                          megabytes(qint64(contacts.size())), ""});
            table.addRow({"  the rest (SQLite, checksums, meshes, document)",
                          formatSeconds(total - storeSeconds - contactsSeconds), "", "by difference"});
        }
    } catch (const model::ProjectFileError& error) {
        return failed(error);
    }
    return printed(table);
}

int runProject(const std::vector<std::string>& arguments)
{
    examples::Parameters tower{{"levels", 10}, {"bays", 32}};
    model::PreprocessingSettings settings;
    settings.broadResolution = 0;
    settings.denseResolution = 9;
    settings.dualMidpoints = 4;
    std::string keep, from;
    if (arguments.size() == 2 && arguments[0] == "--reopen")  // time reopening an existing file only
        return reopenOnly(QString::fromStdString(arguments[1]));
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        if (i + 1 == arguments.size()) {
            usage();
            return 2;
        }
        const std::string& value = arguments[++i];
        const int n = value == "off" ? 0 : std::atoi(value.c_str());
        if (a == "--levels")
            tower["levels"] = n;
        else if (a == "--bays")
            tower["bays"] = n;
        else if (a == "--broad")
            settings.broadResolution = n;
        else if (a == "--dense")
            settings.denseResolution = n;
        else if (a == "--dual")
            settings.dualMidpoints = n;
        else if (a == "--keep")
            keep = value;
        else if (a == "--from")
            from = value;
        else {
            usage();
            return 2;
        }
    }
    QTemporaryDir temporary;
    const QDir dir(keep.empty() ? temporary.path() : QString::fromStdString(keep));
    const QString path = dir.filePath(QStringLiteral("tower.unbolt"));
    const QString copyPath = dir.filePath(QStringLiteral("tower-copy.unbolt"));
    for (const QString& old : {path, copyPath, model::recoveryPathFor(path)})
        QFile::remove(old);  // the first save writes a new file

    Table table({"step", "time", "file", "notes"});
    model::ProjectData data;
    if (!from.empty()) {  // a project preprocessed before (--keep): skip generating and preprocessing
        try {
            data = model::readProjectFile(QString::fromStdString(from));
        } catch (const model::ProjectFileError& error) {
            return failed(error);
        }
        settings = data.preprocessing;
    } else {
        generateAndPreprocess(data, tower, settings, table);
    }
    char preprocessNote[160];
    std::snprintf(preprocessNote, sizeof preprocessNote, "broad %s, dense %d, dual %d; store %s in memory (%zu pairs)",
                  settings.broadResolution ? std::to_string(settings.broadResolution).c_str() : "off",
                  settings.denseResolution, settings.dualMidpoints,
                  megabytes(qint64(data.blocking->store.byteSize())).c_str(),
                  data.blocking->store.storedDirectedPairs());
    table.addRow({"blocking data", "", "", preprocessNote});

    try {
        Stopwatch saveWatch;
        model::saveProjectFile(path, data);
        table.addRow({"first save (meshes, store, document)", formatSeconds(saveWatch.seconds()),
                      megabytes(QFileInfo(path).size()), "one transaction, temporary file renamed"});

        data.assembly.parts[7].name = QStringLiteral("renamed");
        data.annotations[{7}] = {QStringLiteral("A step"), QStringLiteral("Its notes")};
        Stopwatch editWatch;
        model::saveProjectFile(path, data);
        table.addRow({"save after an edit (in place)", formatSeconds(editWatch.seconds()),
                      megabytes(QFileInfo(path).size()), "document only; meshes and store untouched"});

        Stopwatch copyWatch;
        model::saveProjectFileAs(path, copyPath, data);
        table.addRow(
            {"Save As (backup API)", formatSeconds(copyWatch.seconds()), megabytes(QFileInfo(copyPath).size()), ""});

        Stopwatch recoveryWatch;
        const QString recovery = model::recoveryPathFor(path);
        model::writeRecoveryFile(recovery, path, data);
        table.addRow({"autosave (recovery file)", formatSeconds(recoveryWatch.seconds()),
                      megabytes(QFileInfo(recovery).size()), "edits only"});

        Stopwatch reopenWatch;
        const model::ProjectData reopened = model::readProjectFile(path);
        const double reopenSeconds = reopenWatch.seconds();
        table.addRow({"reopen", formatSeconds(reopenSeconds), megabytes(QFileInfo(path).size()),
                      std::string(model::sameProject(data, reopened) ? "equal to the saved project"
                                                                     : "DIFFERS from the saved project") +
                          (reopenSeconds <= 2 ? ", target <= 2 s met" : ", target <= 2 s MISSED")});
        // How much of a reopen is building the in-memory store from its bytes (not SQLite).
        const std::vector<std::uint8_t> bytes = data.blocking->store.serialize();
        Stopwatch decodeWatch;
        const gpu::BlockingStore decoded = gpu::BlockingStore::deserialize(bytes);
        table.addRow({"  the store decoded alone", formatSeconds(decodeWatch.seconds()),
                      megabytes(qint64(bytes.size())), "gpu::BlockingStore::deserialize, timed on its own"});
    } catch (const model::ProjectFileError& error) {
        return failed(error);
    }
    return printed(table);
}

const bool registered = [] {
    benchmarks().push_back(
        {"project", "[--levels L --bays B --dense R --dual N]  save and reopen the tower project", &runProject});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
