// The planner's notes in words (see planner_note_text.h).
#include "unbolt/model/planner_note_text.h"

#include <QCoreApplication>
#include <QStringList>

namespace unbolt::model {
namespace {

constexpr qsizetype kPairsNamed = 12;  // the sentence names this many pairs, then counts the rest

QString tr(const char* text, int n = -1)
{
    return QCoreApplication::translate("unbolt::model::PlannerNote", text, nullptr, n);
}

QString joinedNames(const std::vector<std::uint32_t>& parts, const Assembly& assembly, const QString& separator)
{
    QStringList names;
    for (std::uint32_t p : parts)
        names << assembly.parts[p].name;
    return names.join(separator);
}

QString listedNames(const std::vector<std::uint32_t>& parts, const Assembly& assembly)
{
    return joinedNames(parts, assembly, QStringLiteral(", "));
}

QString inseparablePairsText(const PlannerNote& note, const Assembly& assembly)
{
    QStringList named;
    for (qsizetype i = 0; i < qsizetype(note.pairs.size()) && i < kPairsNamed; ++i)
        named << pairNames(note.pairs[std::size_t(i)], assembly);
    QString list = named.join(QStringLiteral("; "));
    if (qsizetype(note.pairs.size()) > kPairsNamed)
        list = tr("%1 and %n more", int(note.pairs.size() - kPairsNamed)).arg(list);
    return tr("%n pair(s) of parts cannot be separated by any sampled motion even with only the two present: "
              "they interlock, overlap, or touch where a part could not be eroded (see the overlapping pairs and "
              "the un-eroded parts); fuse them or correct the geometry: %1",
              int(note.pairs.size()))
        .arg(list);
}

}  // namespace

QString unitNames(const std::vector<std::uint32_t>& parts, const Assembly& assembly)
{
    return joinedNames(parts, assembly, QStringLiteral(" + "));
}

QString pairNames(const InseparablePair& pair, const Assembly& assembly)
{
    return QStringLiteral("%1 – %2").arg(unitNames(pair.first, assembly), unitNames(pair.second, assembly));
}

QString plannerNoteText(const PlannerNote& note, const Assembly& assembly)
{
    switch (note.kind) {
    case NoteKind::FusedOnlyBroad:
        return tr("The fused group %1 has no dense or dual samples of its own (no prepared geometry was given): "
                  "only its members' broad samples are used.")
            .arg(listedNames(note.parts, assembly));
    case NoteKind::FusedCannotMove:
        return tr("The fused group %1 has no dense or dual samples of its own (no prepared geometry was given) and "
                  "the store has no broad samples: it cannot move.")
            .arg(listedNames(note.parts, assembly));
    case NoteKind::TargetIsBase:
        return tr("The target %1 is (in the unit of) the base part and stays in place.")
            .arg(listedNames(note.parts, assembly));
    case NoteKind::InseparablePairs:
        return inseparablePairsText(note, assembly);
    case NoteKind::Other:
        break;
    }
    return QString::fromStdString(note.text);
}

}  // namespace unbolt::model
