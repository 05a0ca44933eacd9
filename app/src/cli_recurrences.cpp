// unbolt-cli recurrences and split-stack: the editing accelerators of paper §4.3 for scripts —
// the instances of a selection's constellation, and the partitions a split stack makes —
// optionally applied to a project as fuses (--apply -o OUT.unbolt).
#include "cli_command.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/constraint_propagation.h"
#include "unbolt/model/project.h"
#include "unbolt/model/recurrences.h"
#include "unbolt/model/split_stack.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cmath>
#include <functional>

namespace unbolt::app {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::app::Cli", text);
}

// The options both commands take; `partsOption` names the one that lists parts.
struct EditOptions {
    QString path, jsonPath, output;
    std::optional<std::vector<std::uint32_t>> parts;
    double tolerance = model::kDefaultRecurrenceTolerance;
    bool apply = false;
};

// Returns false when the arguments are bad (after saying why).
bool parseEditOptions(const QStringList& arguments, const QString& command, const QString& partsOption,
                      const QString& usage, EditOptions& options)
{
    const QString prefix = command + QStringLiteral(": ");
    const auto fail = [](const QString& message) {
        badInput(message);
        return false;
    };
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& a = arguments[i];
        if (a == partsOption) {
            options.parts = ++i < arguments.size() ? parseIndices(arguments[i]) : std::nullopt;
            if (!options.parts)
                return fail(prefix + tr("%1 takes part indices such as 3,5 or 3-7").arg(partsOption));
        } else if (a == QLatin1String("--tolerance") && command == QLatin1String("recurrences")) {
            bool ok = false;
            options.tolerance = ++i < arguments.size() ? arguments[i].toDouble(&ok) : -1;
            if (!ok || !std::isfinite(options.tolerance) || options.tolerance <= 0)
                return fail(prefix + tr("--tolerance takes a positive number (relative to the part size)"));
        } else if (a == QLatin1String("--json")) {
            if (++i == arguments.size())
                return fail(prefix + tr("--json needs a file name (- for standard output)"));
            options.jsonPath = arguments[i];
        } else if (a == QLatin1String("--apply")) {
            options.apply = true;
        } else if (a == QLatin1String("-o") || a == QLatin1String("--output")) {
            if (++i == arguments.size())
                return fail(prefix + tr("-o needs a file name"));
            options.output = arguments[i];
        } else if (a.startsWith(QLatin1Char('-'))) {
            return fail(prefix + tr("unknown option \"%1\"").arg(a));
        } else if (options.path.isEmpty()) {
            options.path = a;
        } else {
            return fail(prefix + tr("more than one model given"));
        }
    }
    if (options.path.isEmpty() || !options.parts)
        return fail(prefix + tr("usage: %1").arg(usage));
    if (options.apply != !options.output.isEmpty() || (options.apply && !isProjectFile(options.output)))
        return fail(prefix + tr("--apply and -o OUT.unbolt go together"));
    return true;
}

QJsonArray jsonParts(const std::vector<std::uint32_t>& parts)
{
    QJsonArray list;
    for (std::uint32_t p : parts)
        list.append(qint64(p));
    return list;
}

// Writes `json` to the file (or standard output for "-"); returns an exit status on failure.
std::optional<int> writeJson(const QString& path, const QJsonObject& json)
{
    const QByteArray text = QJsonDocument(json).toJson(QJsonDocument::Indented);
    if (path == QLatin1String("-")) {
        QTextStream(stdout) << text;
        return std::nullopt;
    }
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(text) != text.size())
        return badInput(tr("%1: cannot write the JSON file").arg(path));
    return std::nullopt;
}

// Applies the fuses to the document as one undoable edit and writes it to `output`; says so
// on standard output unless the JSON goes there.
std::optional<int> applyFuses(AssemblyWithContacts& opened, const EditOptions& options,
                              const std::function<QUndoCommand*(model::Project&)>& edit)
{
    model::Project project;
    project.reset(std::move(opened.contents));
    project.undoStack()->push(edit(project));
    try {
        model::writeProjectFile(options.output, project.data());
    } catch (const model::ProjectFileError& error) {
        return badInput(QString::fromUtf8(error.what()));
    }
    if (options.jsonPath != QLatin1String("-"))
        QTextStream(stdout) << tr("Applied \"%1\": %2 partitions, written to %3\n")
                                   .arg(project.undoStack()->text(0))
                                   .arg(project.data().partitions.size())
                                   .arg(options.output);
    return std::nullopt;
}

// Parses the arguments and opens the model or project they name; nullopt (after saying why)
// on bad input.
std::optional<AssemblyWithContacts> parseAndOpen(const QStringList& arguments, const QString& command,
                                                 const QString& partsOption, const QString& usage, EditOptions& options)
{
    if (!parseEditOptions(arguments, command, partsOption, usage, options))
        return std::nullopt;
    return openWithContacts(options.path);
}

}  // namespace

std::optional<AssemblyWithContacts> openWithContacts(const QString& path)
{
    AssemblyWithContacts opened;
    try {
        if (isProjectFile(path))
            opened.contents = model::readProjectFile(path);
        else
            opened.contents.assembly = model::importAssembly(path);
    } catch (const model::ImportError& error) {
        badInput(QString::fromUtf8(error.what()));
        return std::nullopt;
    } catch (const model::ProjectFileError& error) {
        badInput(QString::fromUtf8(error.what()));
        return std::nullopt;
    }
    if (opened.contents.blocking)
        opened.contacts = opened.contents.blocking->contacts;
    else
        opened.contacts = model::contactGraph(opened.contents.assembly, opened.contents.preprocessing.epsilon,
                                              opened.contents.preprocessing.contactDelta);
    return opened;
}

int runRecurrencesCommand(const QStringList& arguments)
{
    EditOptions options;
    std::optional<AssemblyWithContacts> opened =
        parseAndOpen(arguments, QStringLiteral("recurrences"), QStringLiteral("--parts"),
                     tr("unbolt-cli recurrences MODEL|PROJECT --parts IDS [--tolerance T] [--json FILE] "
                        "[--apply -o OUT.unbolt]"),
                     options);
    if (!opened)
        return ExitBadInput;
    const model::Assembly& assembly = opened->contents.assembly;
    model::Recurrences found;
    QElapsedTimer timer;
    timer.start();
    try {
        found = model::findRecurrences(assembly, opened->contacts, *options.parts, options.tolerance);
    } catch (const model::RecurrenceError& error) {
        return badInput(QStringLiteral("recurrences: ") + QString::fromUtf8(error.what()));
    }
    const double milliseconds = double(timer.nsecsElapsed()) * 1e-6;

    if (!options.jsonPath.isEmpty()) {
        QJsonArray instances;
        for (const model::Recurrence& r : found.instances) {
            QJsonArray rotation;
            for (int row = 0; row < 3; ++row)
                rotation.append(jsonVector(r.motion.rotation.row(row).transpose()));
            instances.append(QJsonObject{{QStringLiteral("parts"), jsonParts(r.parts)},
                                         {QStringLiteral("mapping"), jsonParts(r.mapping)},
                                         {QStringLiteral("rotation"), rotation},
                                         {QStringLiteral("translation"), jsonVector(r.motion.translation)}});
        }
        const QJsonObject json{{QStringLiteral("format"), QStringLiteral("unbolt-recurrences")},
                               {QStringLiteral("version"), 1},
                               {QStringLiteral("selection"), jsonParts(found.selection)},
                               {QStringLiteral("anchor"), qint64(found.anchor)},
                               {QStringLiteral("tolerance"), options.tolerance},
                               {QStringLiteral("count"), qint64(found.instances.size())},
                               {QStringLiteral("milliseconds"), milliseconds},
                               {QStringLiteral("instances"), instances}};
        if (const auto status = writeJson(options.jsonPath, json))
            return *status;
    }
    if (options.jsonPath != QLatin1String("-")) {
        QTextStream out(stdout);
        out << tr("%1 instances of the constellation of %2 parts (the selection first), found in %3 ms\n")
                   .arg(found.instances.size())
                   .arg(found.selection.size())
                   .arg(milliseconds, 0, 'f', 3);
        for (std::size_t i = 0; i < found.instances.size(); ++i)
            out << QStringLiteral("%1. ").arg(i + 1) << partNames(assembly, found.instances[i].parts) << '\n';
    }
    if (options.apply) {
        if (found.selection.size() < 2)
            return badInput(tr("recurrences: --apply fuses each instance, which needs two or more parts"));
        const model::Partition fuse{tr("Recurrence"), found.selection};
        if (const auto status = applyFuses(*opened, options, [&](model::Project& project) {
                return new model::PropagateConstraintCommand(&project, model::propagatedFuse(project, found, fuse));
            }))
            return *status;
    }
    return ExitSuccess;
}

int runSplitStackCommand(const QStringList& arguments)
{
    EditOptions options;
    std::optional<AssemblyWithContacts> opened = parseAndOpen(
        arguments, QStringLiteral("split-stack"), QStringLiteral("--separators"),
        tr("unbolt-cli split-stack MODEL|PROJECT --separators IDS [--json FILE] [--apply -o OUT.unbolt]"), options);
    if (!opened)
        return ExitBadInput;
    const model::Assembly& assembly = opened->contents.assembly;
    model::SplitStack stack;
    try {
        stack = model::splitStack(assembly, opened->contacts, *options.parts);
    } catch (const model::SplitStackError& error) {
        return badInput(QStringLiteral("split-stack: ") + QString::fromUtf8(error.what()));
    }
    const std::vector<model::Partition> partitions = stack.partitions(tr("Stack"));

    if (!options.jsonPath.isEmpty()) {
        const auto bound = [](double s) { return std::isinf(s) ? QJsonValue() : QJsonValue(s); };
        QJsonArray layers, sections, fused;
        for (std::size_t k = 0; k < stack.layers.size(); ++k)
            layers.append(QJsonObject{{QStringLiteral("parts"), jsonParts(stack.layers[k])},
                                      {QStringLiteral("position"), stack.layerPositions[k]}});
        for (const model::StackSection& section : stack.sections)
            sections.append(QJsonObject{{QStringLiteral("parts"), jsonParts(section.parts)},
                                        {QStringLiteral("from"), bound(section.from)},
                                        {QStringLiteral("to"), bound(section.to)}});
        for (const model::Partition& p : partitions)
            fused.append(QJsonObject{{QStringLiteral("name"), p.name}, {QStringLiteral("parts"), jsonParts(p.parts)}});
        const QJsonObject json{{QStringLiteral("format"), QStringLiteral("unbolt-split-stack")},
                               {QStringLiteral("version"), 1},
                               {QStringLiteral("separators"), jsonParts(*options.parts)},
                               {QStringLiteral("axis"), jsonVector(stack.axis)},
                               {QStringLiteral("origin"), jsonVector(stack.origin)},
                               {QStringLiteral("layers"), layers},
                               {QStringLiteral("sections"), sections},
                               {QStringLiteral("unassigned"), jsonParts(stack.unassigned)},
                               {QStringLiteral("partitions"), fused}};
        if (const auto status = writeJson(options.jsonPath, json))
            return *status;
    }
    if (options.jsonPath != QLatin1String("-")) {
        QTextStream out(stdout);
        out << tr("Stacking axis %1 through %2, %3 separator layers\n")
                   .arg(formatVector(stack.axis), formatVector(stack.origin))
                   .arg(stack.layers.size());
        for (std::size_t k = 0; k < stack.sections.size(); ++k) {
            const QString where = k == 0                     ? tr("Below layer 1")
                                  : k == stack.layers.size() ? tr("Above layer %1").arg(k)
                                                             : tr("Between layers %1 and %2").arg(k).arg(k + 1);
            out << tr("%1: %2 parts: %3\n")
                       .arg(where)
                       .arg(stack.sections[k].parts.size())
                       .arg(partNames(assembly, stack.sections[k].parts));
        }
        if (!stack.unassigned.empty())
            out << tr("Across a layer (left unfused): %1\n").arg(partNames(assembly, stack.unassigned));
        out << tr("%1 partitions\n").arg(partitions.size());
    }
    if (options.apply)
        if (const auto status = applyFuses(*opened, options, [&](model::Project& project) {
                std::vector<model::Partition> accepted;
                for (const model::Partition& p : partitions)
                    if (project.partitionProblem(p.parts).isEmpty())
                        accepted.push_back(p);
                return new model::SplitStackCommand(&project, accepted);
            }))
            return *status;
    return ExitSuccess;
}

}  // namespace unbolt::app
