// Sequence JSON writer (see sequence_json.h).
#include "unbolt/model/sequence_json.h"

#include "json_values.h"

#include "unbolt/model/planner_note_text.h"
#include "unbolt/model/project_file.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <cmath>

namespace unbolt::model {
namespace {

using detail::partsJson;
using detail::vectorJson;

QJsonObject motionJson(const Motion& motion)
{
    QJsonObject m;
    if (motion.isTranslation()) {
        m[QStringLiteral("kind")] = QStringLiteral("translate");
        m[QStringLiteral("direction")] = vectorJson(motion.segments.front().direction);
    } else {
        m[QStringLiteral("kind")] = QStringLiteral("path");
        QJsonArray segments;
        for (const gpu::PathSegment& s : motion.segments)
            segments.append(
                QJsonObject{{QStringLiteral("direction"), vectorJson(s.direction)},
                            {QStringLiteral("length"), std::isinf(s.length) ? QJsonValue() : QJsonValue(s.length)}});
        m[QStringLiteral("segments")] = segments;
    }
    m[QStringLiteral("source")] = QString::fromLatin1(motionSourceName(motion.source));
    if (motion.sample >= 0)
        m[QStringLiteral("sample")] = qint64(motion.sample);
    return m;
}

QString noteKindName(NoteKind kind)
{
    switch (kind) {
    case NoteKind::FusedOnlyBroad:
        return QStringLiteral("fused-only-broad");
    case NoteKind::FusedCannotMove:
        return QStringLiteral("fused-cannot-move");
    case NoteKind::TargetIsBase:
        return QStringLiteral("target-is-base");
    case NoteKind::InseparablePairs:
        return QStringLiteral("inseparable-pairs");
    case NoteKind::Other:
        break;
    }
    return QStringLiteral("other");
}

// Each note: its kind, the sentence with the parts' names, the parts it concerns and, for
// inseparable pairs, each pair as its two units' parts.
QJsonArray notesJson(const Assembly& assembly, const std::vector<PlannerNote>& notes)
{
    QJsonArray array;
    for (const PlannerNote& note : notes) {
        QJsonObject n{{QStringLiteral("kind"), noteKindName(note.kind)},
                      {QStringLiteral("text"), plannerNoteText(note, assembly)},
                      {QStringLiteral("parts"), partsJson(note.parts)}};
        if (!note.pairs.empty()) {
            QJsonArray pairs;
            for (const InseparablePair& pair : note.pairs)
                pairs.append(QJsonArray{partsJson(pair.first), partsJson(pair.second)});
            n[QStringLiteral("pairs")] = pairs;
        }
        array.append(n);
    }
    return array;
}

}  // namespace

QJsonObject sequenceJson(const Assembly& assembly, const PlanResult& result)
{
    QJsonArray parts;
    for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
        const gpu::BoundingBox box = worldBoundingBox(assembly, assembly.parts[i]);
        parts.append(QJsonObject{{QStringLiteral("index"), qint64(i)},
                                 {QStringLiteral("name"), assembly.parts[i].name},
                                 {QStringLiteral("bbox_min"), vectorJson(box.min)},
                                 {QStringLiteral("bbox_max"), vectorJson(box.max)}});
    }
    QJsonArray steps;
    for (const PlanStep& step : result.steps) {
        QJsonObject s{{QStringLiteral("parts"), partsJson(step.parts)},
                      {QStringLiteral("motion"), motionJson(step.motion)},
                      {QStringLiteral("blocked_by"), partsJson(step.blockers)}};
        if (step.parent >= 0) {
            s[QStringLiteral("subassembly_of_step")] = step.parent;
            s[QStringLiteral("depth")] = step.depth;
        }
        steps.append(s);
    }
    QJsonArray stuck;
    for (const StuckUnit& u : result.stuck) {
        QJsonObject s{{QStringLiteral("parts"), partsJson(u.parts)},
                      {QStringLiteral("blocked_by"), partsJson(u.blockedBy)},
                      {QStringLiteral("reason"), u.reason == StuckReason::Blocked
                                                     ? QStringLiteral("blocked")
                                                     : QStringLiteral("would-leave-floating")}};
        if (u.best)
            s[QStringLiteral("best_motion")] = motionJson(u.best->motion);
        if (u.parent >= 0)
            s[QStringLiteral("subassembly_of_step")] = u.parent;
        stuck.append(s);
    }
    QJsonObject json{{QStringLiteral("format"), QStringLiteral("unbolt-sequence")},
                     {QStringLiteral("version"), 1},
                     {QStringLiteral("units"), assembly.units},
                     {QStringLiteral("parts"), parts},
                     {QStringLiteral("steps"), steps},
                     {QStringLiteral("remaining"), partsJson(result.remaining)},
                     {QStringLiteral("stuck"), stuck}};
    if (result.interlocking)
        json[QStringLiteral("interlocking")] =
            QJsonObject{{QStringLiteral("parts"), partsJson(result.interlocking->parts)},
                        {QStringLiteral("verified"), result.interlocking->verified}};
    if (!result.keptTogether.empty()) {
        QJsonArray together;
        for (const KeptTogether& k : result.keptTogether)
            together.append(QJsonObject{{QStringLiteral("parts"), partsJson(k.parts)},
                                        {QStringLiteral("subassembly_of_step"), k.parent}});
        json[QStringLiteral("kept_together")] = together;
    }
    if (!result.addedForStability.empty())
        json[QStringLiteral("added_for_stability")] = partsJson(result.addedForStability);
    if (!result.notes.empty())
        json[QStringLiteral("notes")] = notesJson(assembly, result.notes);
    return json;
}

void writeSequenceJson(const QString& path, const Assembly& assembly, const PlanResult& result)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw ProjectFileError(QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()).toStdString());
    file.write(QJsonDocument(sequenceJson(assembly, result)).toJson(QJsonDocument::Indented));
    if (!file.commit())
        throw ProjectFileError(QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()).toStdString());
}

}  // namespace unbolt::model
