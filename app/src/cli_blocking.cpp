// unbolt-cli preprocess, blockers and stats: the blocking engine from the command line.
#include "cli_command.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/planner.h"
#include "unbolt/model/project_file.h"
#include "unbolt/model/project_statistics.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QTextStream>

#include <array>
#include <cmath>
#include <optional>

namespace unbolt::app {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::app::Cli", text);
}

}  // namespace

// Parses one preprocessing option at arguments[i]; returns false if it is not one, throws a
// QString for a bad value.
namespace {

// "off" as 0, else an integer in [minimum, maximum]; nullopt for anything else.
std::optional<int> countOrOff(const QString& text, int minimum, int maximum)
{
    if (text == QLatin1String("off"))
        return 0;
    bool ok = false;
    const int n = text.toInt(&ok);
    return ok && n >= minimum && n <= maximum ? std::optional<int>(n) : std::nullopt;
}

}  // namespace

bool parseImportOption(const QStringList& arguments, qsizetype& i, model::ImportOptions& options)
{
    const QString& a = arguments[i];
    if (a == QLatin1String("--ldraw-library")) {
        if (++i == arguments.size())
            throw tr("--ldraw-library needs a folder");
        options.ldrawLibrary = arguments[i];
        return true;
    }
    if (a != QLatin1String("--deflection") && a != QLatin1String("--angular-deflection"))
        return false;
    if (++i == arguments.size())
        throw tr("%1 needs a value").arg(a);
    QString text = arguments[i];
    const bool percent = text.endsWith(QLatin1Char('%'));
    if (percent)
        text.chop(1);
    bool ok = false;
    const double x = text.toDouble(&ok);
    if (a == QLatin1String("--deflection")) {
        if (!ok || !std::isfinite(x) || x <= 0 || (percent && x >= 100))
            throw tr("--deflection takes a length > 0 in model units or a percentage of the part's size (0.2%), "
                     "not \"%1\"")
                .arg(arguments[i]);
        options.linearDeflection = percent ? 0.0 : x;
        if (percent)
            options.relativeDeflection = x / 100.0;
    } else {
        if (!ok || percent || !(x > 0 && x < 90))
            throw tr("--angular-deflection takes an angle in degrees between 0 and 90, not \"%1\"").arg(arguments[i]);
        options.angularDeflection = x * M_PI / 180.0;
    }
    return true;
}

bool parsePreprocessOption(const QStringList& arguments, qsizetype& i, PreprocessOptions& options)
{
    if (parseImportOption(arguments, i, options.import))
        return true;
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
        const std::optional<int> r = countOrOff(text, 1, 1024);
        if (!r)
            throw tr("--broad takes a resolution from 1 to 1024 or \"off\", not \"%1\"").arg(text);
        options.settings.broadResolution = *r;
    } else if (a == QLatin1String("--dense")) {
        const QString text = value();
        bool ok = false;
        const int r = text.toInt(&ok);
        if (!ok || r < 1 || r > 4095 || r % 2 == 0)
            throw tr("--dense takes an odd resolution from 1 to 4095, not \"%1\"").arg(text);
        options.settings.denseResolution = r;
    } else if (a == QLatin1String("--alpha")) {
        const double degrees = number(0);
        if (!(degrees > 0 && degrees < 90))
            throw tr("--alpha takes a cone half-angle in degrees between 0 and 90, not %1").arg(degrees);
        options.settings.coneAngle = degrees * M_PI / 180.0;
    } else if (a == QLatin1String("--dual")) {
        const QString text = value();
        const std::optional<int> n = countOrOff(text, 0, 65536);
        if (!n)
            throw tr("--dual takes a number of midpoints from 0 to 65536 or \"off\", not \"%1\"").arg(text);
        options.settings.dualMidpoints = *n;
    } else if (a == QLatin1String("--no-catalog")) {
        options.settings.catalog = false;
    } else if (a == QLatin1String("--no-filter")) {
        options.settings.primitives.filter = false;
    } else {
        return false;
    }
    return true;
}

model::ProjectData preprocessModel(const QString& path, const PreprocessOptions& options)
{
    if (const std::string problem = gpu::settingsProblem(options.settings); !problem.empty())
        throw model::ImportError(problem);
    model::ProjectData contents;
    contents.assembly = model::importAssembly(path, options.import);
    contents.modelRevision = model::newRevision();
    const gpu::BlockingSettings& s = options.settings;
    contents.preprocessing = {s.epsilon,       s.broadResolution, s.denseResolution,   s.coneAngle,
                              s.dualMidpoints, s.catalog,         s.primitives.filter, s.contactDelta};
    const gpu::BlockingModel blocking = gpu::preprocess(model::blockingScene(contents.assembly),
                                                        model::blockingSettings(contents.assembly, options.settings));
    if (!blocking.backendNotice.empty())
        QTextStream(stderr) << "unbolt-cli: " << QString::fromStdString(blocking.backendNotice) << '\n';
    contents.blocking = model::blockingData(blocking);
    contents.blockingRevision = model::newRevision();
    return contents;
}

bool isProjectFile(const QString& path)
{
    return QFileInfo(path).suffix().toLower() == QLatin1String("unbolt");
}

// A project as given, or a model preprocessed on the fly with `options`.
model::ProjectData openModelOrProject(const QString& path, const PreprocessOptions& options)
{
    if (isProjectFile(path)) {
        model::ProjectData contents = model::readProjectFile(path);
        if (!contents.blocking)
            throw model::ProjectFileError(tr("%1: the project has not been preprocessed").arg(path).toStdString());
        return contents;
    }
    return preprocessModel(path, options);
}

std::optional<model::ProjectData> openForCommand(const QString& path, const PreprocessOptions& options)
{
    try {
        return openModelOrProject(path, options);
    } catch (const model::ImportError& error) {
        badInput(QString::fromUtf8(error.what()));
    } catch (const model::ProjectFileError& error) {
        badInput(QString::fromUtf8(error.what()));
    }
    return std::nullopt;
}

QJsonArray jsonVector(const Eigen::Vector3d& v)
{
    return {v.x(), v.y(), v.z()};
}

QString formatVector(const Eigen::Vector3d& v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x(), 0, 'f', 6).arg(v.y(), 0, 'f', 6).arg(v.z(), 0, 'f', 6);
}

namespace {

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
        const model::ProjectData contents = preprocessModel(modelPath, options);
        model::writeProjectFile(output, contents);
        const gpu::PreprocessStatistics& s = contents.blocking->statistics;
        QTextStream(stdout) << tr("%1: %2 parts, %3 catalog entries (exhaustion %4 %), %5 blocking pairs stored "
                                  "(%6 bytes), preprocessed in %7 s, written to %8\n")
                                   .arg(modelPath)
                                   .arg(s.parts)
                                   .arg(s.catalogEntries)
                                   .arg(100 * s.exhaustion, 0, 'f', 3)
                                   .arg(contents.blocking->store.storedPairs())
                                   .arg(formatCount(contents.blocking->store.byteSize()))
                                   .arg(s.secondsTotal, 0, 'f', 2)
                                   .arg(output);
    } catch (const model::ImportError& error) {
        return badInput(QString::fromUtf8(error.what()));
    } catch (const model::ProjectFileError& error) {
        return badInput(QString::fromUtf8(error.what()));
    }
    return ExitSuccess;
}

namespace {

// The sampled motion `blockers` reports on: what it is, its blockers among all other parts.
struct SampledMotion {
    QString kind;  // broad, dense or dual
    qint64 index = 0;
    QJsonObject details;  // direction, or path
    QString description;  // for the text output
    std::vector<std::uint32_t> blockers;
};

// Parses "KA,KB,I".
std::optional<std::array<int, 3>> parseDual(const QString& text)
{
    const QStringList fields = text.split(QLatin1Char(','));
    if (fields.size() != 3)
        return std::nullopt;
    std::array<int, 3> values{};
    for (int k = 0; k < 3; ++k) {
        bool ok = false;
        values[std::size_t(k)] = fields[k].toInt(&ok);
        if (!ok)
            return std::nullopt;
    }
    return values;
}

}  // namespace

int runBlockersCommand(const QStringList& arguments)
{
    PreprocessOptions options;
    QString path;
    std::optional<long> part;
    std::optional<Eigen::Vector3d> direction;
    std::optional<int> axis;
    std::optional<std::array<int, 3>> dual;
    bool json = false;
    try {
        for (qsizetype i = 0; i < arguments.size(); ++i) {
            const QString& a = arguments[i];
            // --dual with three comma-separated values asks for a dual sample; a bare number
            // is the preprocessing option.
            if (a == QLatin1String("--dual") && i + 1 < arguments.size() &&
                arguments[i + 1].contains(QLatin1Char(','))) {
                dual = parseDual(arguments[++i]);
                if (!dual)
                    return badInput(tr("blockers: --dual takes KA,KB,I (two axes 0–5 and a midpoint index)"));
                continue;
            }
            if (parsePreprocessOption(arguments, i, options))
                continue;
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
            } else if (a == QLatin1String("--axis")) {
                bool ok = false;
                const int k = ++i < arguments.size() ? arguments[i].toInt(&ok) : -1;
                if (!ok || k < 0 || k > 5)
                    return badInput(tr("blockers: --axis takes 0–5 (+e1, −e1, +e2, −e2, +e3, −e3)"));
                axis = k;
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
    if (path.isEmpty() || !part || int(direction.has_value()) + int(axis.has_value()) + int(dual.has_value()) != 1)
        return badInput(tr("blockers: usage: unbolt-cli blockers MODEL|PROJECT --part I "
                           "[--direction X,Y,Z | --axis K | --dual KA,KB,I] [--json]"));

    std::optional<model::ProjectData> opened = openForCommand(path, options);
    if (!opened)
        return ExitBadInput;
    model::ProjectData& contents = *opened;
    const model::Assembly& assembly = contents.assembly;
    if (*part >= long(assembly.parts.size()))
        return badInput(
            tr("blockers: --part %1 is out of range (the model has %2 parts)").arg(*part).arg(assembly.parts.size()));
    const std::uint32_t moving = std::uint32_t(*part);
    const gpu::BlockingStore& store = contents.blocking->store;
    SampledMotion motion;
    if (direction) {
        if (store.broadSampler().sampleCount() == 0)
            return badInput(tr("blockers: the project was preprocessed without broad samples (--broad off)"));
        const std::uint32_t sample = store.broadSampler().nearest(*direction);
        const Eigen::Vector3d used = store.broadSampler().direction(sample);
        motion = {QStringLiteral("broad"), qint64(sample), QJsonObject{{QStringLiteral("direction"), jsonVector(used)}},
                  tr("broad sample %1 along %2").arg(sample).arg(formatVector(used)),
                  store.broadBlockers(moving, sample)};
    } else if (!store.hasMotionSamples()) {
        return badInput(tr("blockers: the project has no dense or dual samples (preprocess it again)"));
    } else if (axis) {
        // The motion the planner would use along the axis: the centre sample if free, else the
        // free cone sample nearest to the axis; the centre when none is free.
        const gpu::MotionQueries q = store.motions(moving);
        const auto free = q.coneMotion(*axis);
        const gpu::ConeMotion used = free ? *free : q.coneSample(*axis, store.motionLayout().cone.centre());
        motion = {
            QStringLiteral("dense"), qint64(used.sample),
            QJsonObject{{QStringLiteral("direction"), jsonVector(used.direction)},
                        {QStringLiteral("axis"), *axis},
                        {QStringLiteral("axis_direction"), jsonVector(q.axes().direction(*axis))}},
            tr("dense sample %1 of axis %2 along %3").arg(used.sample).arg(*axis).arg(formatVector(used.direction)),
            q.coneBlockers(*axis, used.sample)};
    } else {
        const auto [ka, kb, i] = *dual;
        if (!gpu::perpendicularAxes(ka, kb))
            return badInput(tr("blockers: --dual needs two perpendicular axes from 0–5, not %1,%2").arg(ka).arg(kb));
        const int n = store.motionLayout().dualMidpoints;
        if (i < 0 || i >= n)
            return badInput(tr("blockers: --dual midpoint %1 is out of range (the project has %2)").arg(i).arg(n));
        const gpu::MotionQueries q = store.motions(moving);
        const gpu::DualMotion d = q.dualSample(ka, kb, i);
        const QJsonArray segments{
            QJsonObject{{QStringLiteral("direction"), jsonVector(d.first)}, {QStringLiteral("length"), d.length}},
            QJsonObject{{QStringLiteral("direction"), jsonVector(d.second)}, {QStringLiteral("length"), QJsonValue()}}};
        motion = {QStringLiteral("dual"), qint64(gpu::dualPairIndex(ka, kb) * n + i),
                  QJsonObject{{QStringLiteral("path"), QJsonObject{{QStringLiteral("kind"), QStringLiteral("path")},
                                                                   {QStringLiteral("segments"), segments}}}},
                  tr("dual sample %1,%2,%3: %4 along %5, then along %6")
                      .arg(ka)
                      .arg(kb)
                      .arg(i)
                      .arg(d.length, 0, 'g', 6)
                      .arg(formatVector(d.first), formatVector(d.second)),
                  q.dualBlockers(ka, kb, i)};
    }

    QTextStream out(stdout);
    if (json) {
        QJsonArray list;
        for (std::uint32_t b : motion.blockers)
            list.append(
                QJsonObject{{QStringLiteral("index"), qint64(b)}, {QStringLiteral("name"), assembly.parts[b].name}});
        QJsonObject sample{{QStringLiteral("kind"), motion.kind}, {QStringLiteral("index"), motion.index}};
        QJsonObject result{{QStringLiteral("part"), qint64(*part)},
                           {QStringLiteral("name"), assembly.parts[moving].name},
                           {QStringLiteral("blockers"), list},
                           {QStringLiteral("free"), motion.blockers.empty()}};
        if (direction)
            result[QStringLiteral("requested")] = jsonVector(*direction);
        for (auto it = motion.details.begin(); it != motion.details.end(); ++it) {
            sample[it.key()] = it.value();
            if (it.key() == QLatin1String("direction") || it.key() == QLatin1String("path"))
                result[it.key()] = it.value();
        }
        result[QStringLiteral("sample")] = sample;
        out << QJsonDocument(result).toJson(QJsonDocument::Indented);
    } else {
        out << tr("Part %1 (%2), %3:\n").arg(*part).arg(assembly.parts[moving].name, motion.description);
        if (motion.blockers.empty())
            out << tr("  free: no other part blocks this motion\n");
        for (std::uint32_t b : motion.blockers)
            out << tr("  blocked by %1 (%2)\n").arg(b).arg(assembly.parts[b].name);
    }
    return ExitSuccess;
}

namespace {

// The stats line on open parts closed for blocking (none without open parts).
QString closingLine(const model::Assembly& assembly)
{
    const QString summary = model::closingSummary(model::describeAssembly(assembly));
    return summary.isEmpty() ? QString() : tr("Open parts:             %1\n").arg(summary);
}

}  // namespace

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
    std::optional<model::ProjectData> opened = openForCommand(path, options);
    if (!opened)
        return ExitBadInput;
    model::ProjectData& contents = *opened;
    const model::BlockingData& b = *contents.blocking;
    const gpu::PreprocessStatistics& s = b.statistics;
    const gpu::StoreSizes sizes = b.store.sizes();
    const model::GeometryProblemCounts problems = model::geometryProblems(b);
    const double reduction = model::primitiveReduction(s);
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
        << tr("Dense cones:            6 × %1 samples (r = %2, α = %3°)\n")
               .arg(b.store.motionLayout().cone.sampleCount())
               .arg(b.store.motionLayout().cone.resolution())
               .arg(b.store.motionLayout().cone.halfAngle() * 180 / M_PI, 0, 'g', 4)
        << tr("Dual midpoints:         %1\n")
               .arg(b.store.motionLayout().dualMidpoints > 0
                        ? QStringLiteral("24 × %1").arg(b.store.motionLayout().dualMidpoints)
                        : tr("off"))
        << tr("Contacts:               %1\n").arg(b.contacts.contacts.size())
        << tr("Overlapping pairs:      %1\n").arg(b.overlaps.size())
        << tr("Thin or un-eroded geometries: %1 / %2\n").arg(problems.thin).arg(problems.unEroded)
        << closingLine(contents.assembly)
        << tr("Store:                  %1 pairs, %2 directed pairs, %3 bytes "
              "(broad %4, dense %5, depth %6, dual %7)\n")
               .arg(b.store.storedPairs())
               .arg(b.store.storedDirectedPairs())
               .arg(formatCount(sizes.total), formatCount(sizes.broad), formatCount(sizes.dense),
                    formatCount(sizes.depth), formatCount(sizes.dual))
        << tr("T_prep:                 %1 s (preparation %2, catalog %3, contacts %4, sampling %5; %6 backend)\n")
               .arg(s.secondsTotal, 0, 'f', 2)
               .arg(s.secondsPreparation, 0, 'f', 2)
               .arg(s.secondsCatalog, 0, 'f', 2)
               .arg(s.secondsContacts, 0, 'f', 2)
               .arg(s.secondsSampling, 0, 'f', 2)
               .arg(QLatin1String(gpu::backendName(s.backend)));
    // The interference and runtime columns of the paper's Table 1, from a full disassembly
    // with the project's constraints.
    const model::InterferenceStatistics interference = model::interferenceStatistics(contents);
    out << tr("Global:                 %1 parts locally free but globally blocked at some stage\n")
               .arg(interference.global)
        << tr("Dual:                   %1 parts removed by a dual motion with no straight one free\n")
               .arg(interference.dual)
        << tr("Interaction:            %1 constraints\n").arg(model::interactionCount(contents.planConstraints()))
        << tr("T_plan:                 %1 ms (full disassembly: %2 steps, %3 stuck, one thread)\n")
               .arg(interference.planSeconds * 1e3, 0, 'f', 2)
               .arg(interference.steps)
               .arg(interference.stuck);
    if (const std::optional<model::OfficialOrderAgreement>& o = interference.officialOrder)
        out << tr("Official steps:         %1 steps over %2 parts; the planned assembly order agrees on %3 % of "
                  "the %4 part pairs from different steps it orders (τ = %5, %6 pairs tied)\n")
                   .arg(o->steps)
                   .arg(o->parts)
                   .arg(100 * o->agreement(), 0, 'f', 1)
                   .arg(formatCount(o->agreeing + o->disagreeing))
                   .arg(o->tau(), 0, 'f', 3)
                   .arg(formatCount(o->tied));
    for (const gpu::OverlapReport& o : b.overlaps)
        out << tr("  overlap: %1 and %2 by %3\n")
                   .arg(contents.assembly.parts[o.a].name, contents.assembly.parts[o.b].name)
                   .arg(o.depth, 0, 'g', 4);
    return ExitSuccess;
}

}  // namespace unbolt::app
