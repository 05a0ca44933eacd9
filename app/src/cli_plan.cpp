// unbolt-cli plan: a disassembly sequence from the command line (DESIGN.md §5, §7).
#include "cli_command.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/planner.h"
#include "unbolt/model/planner_note_text.h"
#include "unbolt/model/planning_context.h"
#include "unbolt/model/project_statistics.h"
#include "unbolt/model/sequence_json.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <memory>

namespace unbolt::app {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::app::Cli", text);
}

QString formatMotion(const model::Motion& motion)
{
    QStringList segments;
    for (const gpu::PathSegment& s : motion.segments) {
        const QString d = QStringLiteral("(%1, %2, %3)")
                              .arg(s.direction.x(), 0, 'f', 4)
                              .arg(s.direction.y(), 0, 'f', 4)
                              .arg(s.direction.z(), 0, 'f', 4);
        segments << (std::isinf(s.length) ? d : QStringLiteral("%1 × %2").arg(d).arg(s.length, 0, 'g', 6));
    }
    return QStringLiteral("%1 %2").arg(QLatin1String(model::motionSourceName(motion.source)),
                                       segments.join(QStringLiteral(" then ")));
}

}  // namespace

std::optional<std::vector<std::uint32_t>> parseIndices(const QString& text)
{
    std::vector<std::uint32_t> indices;
    for (const QString& field : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QStringList range = field.split(QLatin1Char('-'));
        bool ok1 = false, ok2 = true;
        const long first = range[0].trimmed().toLong(&ok1);
        const long last = range.size() == 2 ? range[1].trimmed().toLong(&ok2) : first;
        if (range.size() > 2 || !ok1 || !ok2 || first < 0 || last < first)
            return std::nullopt;
        for (long i = first; i <= last; ++i)
            indices.push_back(std::uint32_t(i));
    }
    if (indices.empty())
        return std::nullopt;
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    return indices;
}

QString partNames(const model::Assembly& assembly, const std::vector<std::uint32_t>& parts)
{
    QStringList names;
    for (std::uint32_t p : parts)
        names << QStringLiteral("%1 (%2)").arg(p).arg(assembly.parts[p].name);
    return names.join(QStringLiteral(", "));
}

int runPlanCommand(const QStringList& arguments)
{
    PreprocessOptions options;
    QString path, jsonPath;
    std::optional<std::vector<std::uint32_t>> targets;
    std::optional<std::uint32_t> base;
    bool localOnly = false, save = false;
    try {
        for (qsizetype i = 0; i < arguments.size(); ++i) {
            if (parsePreprocessOption(arguments, i, options))
                continue;
            const QString& a = arguments[i];
            if (a == QLatin1String("--targets")) {
                const auto ids = ++i < arguments.size() ? parseIndices(arguments[i]) : std::nullopt;
                if (!ids)
                    return badInput(tr("plan: --targets takes part indices such as 3,5 or 3-7"));
                targets = *ids;
            } else if (a == QLatin1String("--base")) {
                bool ok = false;
                const long index = ++i < arguments.size() ? arguments[i].toLong(&ok) : -1;
                if (!ok || index < 0)
                    return badInput(tr("plan: --base takes a part index"));
                base = std::uint32_t(index);
            } else if (a == QLatin1String("--save")) {
                save = true;
            } else if (a == QLatin1String("--local-only")) {
                localOnly = true;
            } else if (a == QLatin1String("--json")) {
                if (++i == arguments.size())
                    return badInput(tr("plan: --json needs a file name (- for standard output)"));
                jsonPath = arguments[i];
            } else if (a.startsWith(QLatin1Char('-'))) {
                return badInput(tr("plan: unknown option \"%1\"").arg(a));
            } else if (path.isEmpty()) {
                path = a;
            } else {
                return badInput(tr("plan: more than one model given"));
            }
        }
    } catch (const QString& message) {
        return badInput(QStringLiteral("plan: ") + message);
    }
    if (path.isEmpty())
        return badInput(tr("plan: usage: unbolt-cli plan MODEL|PROJECT [--targets IDS] [--base I] [--local-only] "
                           "[--json FILE] [--save]"));
    if (save && !isProjectFile(path))
        return badInput(tr("plan: --save needs a PROJECT.unbolt to save the sequence in"));

    std::optional<model::ProjectData> opened = openForCommand(path, options);
    if (!opened)
        return ExitBadInput;
    model::ProjectData& contents = *opened;
    const model::Assembly& assembly = contents.assembly;
    const model::BlockingData& blocking = *contents.blocking;
    // The project's own constraints and settings; --targets and --base replace theirs.
    model::PlanConstraints constraints = contents.planConstraints();
    if (targets)
        constraints.targets = *targets;
    if (base)
        constraints.base = *base;

    // Global blocking with fused groups' own samples on demand, or local blocking alone.
    std::unique_ptr<model::PlanningContext> global;
    std::unique_ptr<model::LocalUnitMotions> local;
    std::unique_ptr<model::Planner> localPlanner;
    if (localOnly) {
        local = model::localUnitMotions(blocking, assembly.up);
        localPlanner = std::make_unique<model::Planner>(*local, blocking.contacts,
                                                        model::partMasses(model::blockingScene(assembly)));
    } else {
        global = std::make_unique<model::PlanningContext>(assembly, blocking);
    }
    const model::Planner& planner = localOnly ? *localPlanner : global->planner();
    model::PlanResult result;
    QElapsedTimer timer;
    timer.start();
    try {
        result = planner.plan(constraints);
    } catch (const model::PlanConstraintError& error) {
        return badInput(QStringLiteral("plan: ") + QString::fromUtf8(error.what()));
    }
    const double seconds = double(timer.nsecsElapsed()) * 1e-9;
    if (save) {
        contents.sequence = result;
        try {
            model::saveProjectFile(path, contents);
        } catch (const model::ProjectFileError& error) {
            return badInput(QString::fromUtf8(error.what()));
        }
    }

    if (!jsonPath.isEmpty()) {
        if (jsonPath == QLatin1String("-")) {
            QTextStream(stdout) << QJsonDocument(model::sequenceJson(assembly, result)).toJson(QJsonDocument::Indented);
        } else {
            try {
                model::writeSequenceJson(jsonPath, assembly, result);
            } catch (const model::ProjectFileError& error) {
                return badInput(QString::fromUtf8(error.what()));
            }
        }
    }
    if (jsonPath != QLatin1String("-")) {
        QTextStream out(stdout);
        for (std::size_t i = 0; i < result.steps.size(); ++i) {
            const model::PlanStep& s = result.steps[i];
            out << QStringLiteral("%1%2. ").arg(QString(2 * s.depth, QLatin1Char(' '))).arg(i + 1)
                << partNames(assembly, s.parts) << ": " << formatMotion(s.motion) << '\n';
        }
        out << tr("Remaining: %1\n").arg(partNames(assembly, result.remaining));
        for (const model::StuckUnit& s : result.stuck)
            out << tr("Stuck: %1, %2 %3\n")
                       .arg(partNames(assembly, s.parts),
                            s.reason == model::StuckReason::Blocked ? tr("blocked by") : tr("would leave floating"),
                            partNames(assembly, s.blockedBy));
        if (result.interlocking)
            out << tr("Interlocking group (fuse it): %1\n").arg(partNames(assembly, result.interlocking->parts));
        for (const model::PlannerNote& note : result.notes)
            out << tr("Note: %1\n").arg(model::plannerNoteText(note, assembly));
        out << tr("%1 steps, %2 peel rounds, %3 blocking, T_plan %4 ms\n")
                   .arg(result.steps.size())
                   .arg(result.peelRounds)
                   .arg(localOnly ? tr("local-only") : tr("global"))
                   .arg(seconds * 1e3, 0, 'f', 2);
    }
    return result.reachedTargets() ? ExitSuccess : ExitTargetUnreachable;
}

}  // namespace unbolt::app
