// unbolt-cli preprocess, blockers and stats: the blocking engine from the command line.
#include "cli_command.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/project_file.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QTextStream>

#include <cmath>
#include <optional>

namespace unbolt::app {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::app::Cli", text);
}

// Options shared by the commands that may preprocess.
struct PreprocessOptions {
    gpu::BlockingSettings settings;
};

// Parses one preprocessing option at arguments[i]; returns false if it is not one, throws a
// QString for a bad value.
bool parsePreprocessOption(const QStringList& arguments, qsizetype& i, PreprocessOptions& options)
{
    const QString& a = arguments[i];
    auto value = [&]() -> QString {
        if (++i == arguments.size())
            throw tr("%1 needs a value").arg(a);
        return arguments[i];
    };
    auto number = [&](double minimum) {
        const QString text = value();
        bool ok = false;
        const double x = text.toDouble(&ok);
        if (!ok || !std::isfinite(x) || x < minimum)
            throw tr("%1 takes a number ≥ %2, not \"%3\"").arg(a).arg(minimum).arg(text);
        return x;
    };
    if (a == QLatin1String("--backend")) {
        const QString text = value();
        const auto request = gpu::parseBackendRequest(text.toStdString());
        if (!request)
            throw tr("--backend takes auto, cpu or cuda, not \"%1\"").arg(text);
        options.settings.backend = *request;
    } else if (a == QLatin1String("--erosion")) {
        options.settings.epsilon = number(0);
    } else if (a == QLatin1String("--broad")) {
        const QString text = value();
        bool ok = false;
        const int r = text.toInt(&ok);
        if (text == QLatin1String("off"))
            options.settings.broadResolution = 0;
        else if (ok && r >= 1 && r <= 1024)
            options.settings.broadResolution = r;
        else
            throw tr("--broad takes a resolution from 1 to 1024 or \"off\", not \"%1\"").arg(text);
    } else if (a == QLatin1String("--no-catalog")) {
        options.settings.catalog = false;
    } else if (a == QLatin1String("--no-filter")) {
        options.settings.primitives.filter = false;
    } else {
        return false;
    }
    return true;
}

model::ProjectContents preprocessModel(const QString& path, const PreprocessOptions& options)
{
    model::ProjectContents contents;
    contents.assembly = model::importAssembly(path);
    const gpu::BlockingModel blocking = gpu::preprocess(model::blockingScene(contents.assembly), options.settings);
    if (!blocking.backendNotice.empty())
        QTextStream(stderr) << "unbolt-cli: " << QString::fromStdString(blocking.backendNotice) << '\n';
    contents.blocking = model::blockingData(blocking);
    return contents;
}

bool isProjectFile(const QString& path)
{
    return QFileInfo(path).suffix().toLower() == QLatin1String("unbolt");
}

// A project as given, or a model preprocessed on the fly with `options`.
model::ProjectContents openModelOrProject(const QString& path, const PreprocessOptions& options)
{
    if (isProjectFile(path)) {
        model::ProjectContents contents = model::readProjectFile(path);
        if (!contents.blocking)
            throw model::ProjectFileError(tr("%1: the project has not been preprocessed").arg(path).toStdString());
        return contents;
    }
    return preprocessModel(path, options);
}

QJsonArray jsonVector(const Eigen::Vector3d& v)
{
    return {v.x(), v.y(), v.z()};
}

QString formatCount(std::size_t n)
{
    return QLocale::c().toString(qulonglong(n));
}

}  // namespace

int runPreprocessCommand(const QStringList& arguments)
{
    PreprocessOptions options;
    QString modelPath, output;
    try {
        for (qsizetype i = 0; i < arguments.size(); ++i) {
            if (parsePreprocessOption(arguments, i, options))
                continue;
            const QString& a = arguments[i];
            if (a == QLatin1String("-o") || a == QLatin1String("--output")) {
                if (++i == arguments.size())
                    return badInput(tr("preprocess: -o needs a file name"));
                output = arguments[i];
            } else if (a.startsWith(QLatin1Char('-'))) {
                return badInput(tr("preprocess: unknown option \"%1\"").arg(a));
            } else if (modelPath.isEmpty()) {
                modelPath = a;
            } else {
                return badInput(tr("preprocess: more than one model given"));
            }
        }
    } catch (const QString& message) {
        return badInput(QStringLiteral("preprocess: ") + message);
    }
    if (modelPath.isEmpty() || output.isEmpty())
        return badInput(tr("preprocess: usage: unbolt-cli preprocess MODEL -o PROJECT.unbolt [options]"));
    if (!isProjectFile(output))
        return badInput(tr("preprocess: the output must be a .unbolt project file"));
    try {
        const model::ProjectContents contents = preprocessModel(modelPath, options);
        model::writeProjectFile(output, contents);
        const gpu::PreprocessStatistics& s = contents.blocking->statistics;
        QTextStream(stdout) << tr("%1: %2 parts, %3 catalog entries (exhaustion %4 %), %5 blocking pairs stored, "
                                  "preprocessed in %6 s, written to %7\n")
                                   .arg(modelPath)
                                   .arg(s.parts)
                                   .arg(s.catalogEntries)
                                   .arg(100 * s.exhaustion, 0, 'f', 3)
                                   .arg(contents.blocking->store.storedPairs())
                                   .arg(s.secondsTotal, 0, 'f', 2)
                                   .arg(output);
    } catch (const model::ImportError& error) {
        return badInput(QString::fromUtf8(error.what()));
    } catch (const model::ProjectFileError& error) {
        return badInput(QString::fromUtf8(error.what()));
    }
    return ExitSuccess;
}

int runBlockersCommand(const QStringList& arguments)
{
    PreprocessOptions options;
    QString path;
    std::optional<long> part;
    std::optional<Eigen::Vector3d> direction;
    bool json = false;
    try {
        for (qsizetype i = 0; i < arguments.size(); ++i) {
            if (parsePreprocessOption(arguments, i, options))
                continue;
            const QString& a = arguments[i];
            if (a == QLatin1String("--json")) {
                json = true;
            } else if (a == QLatin1String("--part")) {
                bool ok = false;
                if (++i == arguments.size() || (part = arguments[i].toLong(&ok), !ok) || *part < 0)
                    return badInput(tr("blockers: --part takes a part index"));
            } else if (a == QLatin1String("--direction")) {
                const QStringList xyz = ++i < arguments.size() ? arguments[i].split(QLatin1Char(',')) : QStringList();
                bool ok = xyz.size() == 3;
                Eigen::Vector3d d;
                for (int k = 0; k < 3 && ok; ++k)
                    d[k] = xyz[k].toDouble(&ok);
                if (!ok || !d.allFinite() || d.norm() == 0)
                    return badInput(tr("blockers: --direction takes X,Y,Z (not all zero)"));
                direction = d.normalized();
            } else if (a.startsWith(QLatin1Char('-'))) {
                return badInput(tr("blockers: unknown option \"%1\"").arg(a));
            } else if (path.isEmpty()) {
                path = a;
            } else {
                return badInput(tr("blockers: more than one model given"));
            }
        }
    } catch (const QString& message) {
        return badInput(QStringLiteral("blockers: ") + message);
    }
    if (path.isEmpty() || !part || !direction)
        return badInput(tr("blockers: usage: unbolt-cli blockers MODEL|PROJECT --part I --direction X,Y,Z [--json]"));

    model::ProjectContents contents;
    try {
        contents = openModelOrProject(path, options);
    } catch (const model::ImportError& error) {
        return badInput(QString::fromUtf8(error.what()));
    } catch (const model::ProjectFileError& error) {
        return badInput(QString::fromUtf8(error.what()));
    }
    const model::Assembly& assembly = contents.assembly;
    if (*part >= long(assembly.parts.size()))
        return badInput(
            tr("blockers: --part %1 is out of range (the model has %2 parts)").arg(*part).arg(assembly.parts.size()));
    const gpu::BlockingStore& store = contents.blocking->store;
    if (store.broadSampler().sampleCount() == 0)
        return badInput(tr("blockers: the project was preprocessed without broad samples (--broad off)"));
    const std::uint32_t sample = store.broadSampler().nearest(*direction);
    const Eigen::Vector3d used = store.broadSampler().direction(sample);
    const std::vector<std::uint32_t> blockers = store.broadBlockers(std::uint32_t(*part), sample);

    QTextStream out(stdout);
    if (json) {
        QJsonArray list;
        for (std::uint32_t b : blockers)
            list.append(
                QJsonObject{{QStringLiteral("index"), qint64(b)}, {QStringLiteral("name"), assembly.parts[b].name}});
        const QJsonObject result{
            {QStringLiteral("part"), qint64(*part)},
            {QStringLiteral("name"), assembly.parts[std::size_t(*part)].name},
            {QStringLiteral("requested"), jsonVector(*direction)},
            {QStringLiteral("sample"),
             QJsonObject{{QStringLiteral("kind"), QStringLiteral("broad")}, {QStringLiteral("index"), qint64(sample)}}},
            {QStringLiteral("direction"), jsonVector(used)},
            {QStringLiteral("blockers"), list},
            {QStringLiteral("free"), blockers.empty()}};
        out << QJsonDocument(result).toJson(QJsonDocument::Indented);
    } else {
        out << tr("Part %1 (%2), broad sample %3 along (%4, %5, %6):\n")
                   .arg(*part)
                   .arg(assembly.parts[std::size_t(*part)].name)
                   .arg(sample)
                   .arg(used.x(), 0, 'f', 6)
                   .arg(used.y(), 0, 'f', 6)
                   .arg(used.z(), 0, 'f', 6);
        if (blockers.empty())
            out << tr("  free: no other part blocks this motion\n");
        for (std::uint32_t b : blockers)
            out << tr("  blocked by %1 (%2)\n").arg(b).arg(assembly.parts[b].name);
    }
    return ExitSuccess;
}

int runStatsCommand(const QStringList& arguments)
{
    PreprocessOptions options;
    QString path;
    try {
        for (qsizetype i = 0; i < arguments.size(); ++i) {
            if (parsePreprocessOption(arguments, i, options))
                continue;
            if (arguments[i].startsWith(QLatin1Char('-')))
                return badInput(tr("stats: unknown option \"%1\"").arg(arguments[i]));
            if (!path.isEmpty())
                return badInput(tr("stats: more than one model given"));
            path = arguments[i];
        }
    } catch (const QString& message) {
        return badInput(QStringLiteral("stats: ") + message);
    }
    if (path.isEmpty())
        return badInput(tr("stats: usage: unbolt-cli stats MODEL|PROJECT"));
    model::ProjectContents contents;
    try {
        contents = openModelOrProject(path, options);
    } catch (const model::ImportError& error) {
        return badInput(QString::fromUtf8(error.what()));
    } catch (const model::ProjectFileError& error) {
        return badInput(QString::fromUtf8(error.what()));
    }
    const model::BlockingData& b = *contents.blocking;
    const gpu::PreprocessStatistics& s = b.statistics;
    int thin = 0, unEroded = 0;
    for (const gpu::GeometryReport& r : b.geometryReports) {
        thin += r.thin ? 1 : 0;
        unEroded += r.status != gpu::ErosionStatus::Eroded ? 1 : 0;
    }
    const double reduction =
        s.primitivesKept.total() ? double(s.primitivesCandidates.total()) / double(s.primitivesKept.total()) : 0.0;
    QTextStream out(stdout);
    out << tr("Parts:                  %1\n").arg(s.parts)
        << tr("Placed triangles:       %1\n").arg(formatCount(s.placedTriangles))
        << tr("Catalog entries:        %1 of %2 pairs\n").arg(formatCount(s.catalogEntries), formatCount(s.pairs))
        << tr("C-space exhaustion:     %1 %\n").arg(100 * s.exhaustion, 0, 'f', 4)
        << tr("Primitives before:      %1 (FV %2, VF %3, EE %4)\n")
               .arg(formatCount(s.primitivesCandidates.total()), formatCount(s.primitivesCandidates.faceVertex),
                    formatCount(s.primitivesCandidates.vertexFace), formatCount(s.primitivesCandidates.edgeEdge))
        << tr("Primitives after:       %1 (FV %2, VF %3, EE %4), %5× fewer\n")
               .arg(formatCount(s.primitivesKept.total()), formatCount(s.primitivesKept.faceVertex),
                    formatCount(s.primitivesKept.vertexFace), formatCount(s.primitivesKept.edgeEdge))
               .arg(reduction, 0, 'f', 1)
        << tr("Erosion ε, contact δ:   %1, %2 %3\n")
               .arg(b.epsilon, 0, 'g', 4)
               .arg(b.contactDelta, 0, 'g', 4)
               .arg(contents.assembly.units)
        << tr("Broad samples:          %1\n")
               .arg(b.broadResolution > 0 ? QStringLiteral("6 × %1 × %1").arg(b.broadResolution) : tr("off"))
        << tr("Contacts:               %1\n").arg(b.contacts.contacts.size())
        << tr("Overlapping pairs:      %1\n").arg(b.overlaps.size())
        << tr("Thin or un-eroded geometries: %1 / %2\n").arg(thin).arg(unEroded)
        << tr("Store:                  %1 pairs, %2 bytes\n")
               .arg(b.store.storedPairs())
               .arg(formatCount(b.store.byteSize()))
        << tr("T_prep:                 %1 s (preparation %2, catalog %3, contacts %4, sampling %5; %6 backend)\n")
               .arg(s.secondsTotal, 0, 'f', 2)
               .arg(s.secondsPreparation, 0, 'f', 2)
               .arg(s.secondsCatalog, 0, 'f', 2)
               .arg(s.secondsContacts, 0, 'f', 2)
               .arg(s.secondsSampling, 0, 'f', 2)
               .arg(QLatin1String(gpu::backendName(s.backend)));
    for (const gpu::OverlapReport& o : b.overlaps)
        out << tr("  overlap: %1 and %2 by %3\n")
                   .arg(contents.assembly.parts[o.a].name, contents.assembly.parts[o.b].name)
                   .arg(o.depth, 0, 'g', 4);
    return ExitSuccess;
}

}  // namespace unbolt::app
