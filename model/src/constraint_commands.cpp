// Constraint edits (see constraint_commands.h).
#include "unbolt/model/constraint_commands.h"

#include <algorithm>

namespace unbolt::model {

FusePartsCommand::FusePartsCommand(Project* project, Partition partition, QUndoCommand* parent)
    : ProjectCommand(project, undoText("Fuse %n Part(s)", int(partition.parts.size())), parent),
      m_partition(std::move(partition))
{
}

void FusePartsCommand::redo()
{
    data().partitions.push_back(m_partition);
    announce({PartitionsChanged, m_partition.parts, {}});
}

void FusePartsCommand::undo()
{
    data().partitions.pop_back();
    announce({PartitionsChanged, m_partition.parts, {}});
}

CollapsePartitionCommand::CollapsePartitionCommand(Project* project, std::size_t partition, QUndoCommand* parent)
    : ProjectCommand(project, undoText("Collapse Partition"), parent), m_index(partition),
      m_partition(project->data().partitions.at(partition))
{
}

void CollapsePartitionCommand::redo()
{
    data().partitions.erase(data().partitions.begin() + std::ptrdiff_t(m_index));
    announce({PartitionsChanged, m_partition.parts, {}});
}

void CollapsePartitionCommand::undo()
{
    data().partitions.insert(data().partitions.begin() + std::ptrdiff_t(m_index), m_partition);
    announce({PartitionsChanged, m_partition.parts, {}});
}

DesignateMotionCommand::DesignateMotionCommand(Project* project, DesignatedMotion designated, QUndoCommand* parent)
    : ProjectCommand(project,
                     designated.motion.source == MotionSource::Path ? undoText("Designate Cascaded Path")
                                                                    : undoText("Designate Removal Action"),
                     parent),
      m_designated(std::move(designated))
{
}

void DesignateMotionCommand::redo()
{
    std::vector<DesignatedMotion>& list = data().constraints.designated;
    const auto it = std::find_if(list.begin(), list.end(),
                                 [&](const DesignatedMotion& other) { return other.parts == m_designated.parts; });
    m_index = std::size_t(it - list.begin());
    if (it != list.end()) {
        m_replaced = *it;
        *it = m_designated;
    } else {
        m_replaced.reset();
        list.push_back(m_designated);
    }
    announce({ConstraintsChanged, m_designated.parts, {}});
}

void DesignateMotionCommand::undo()
{
    std::vector<DesignatedMotion>& list = data().constraints.designated;
    if (m_replaced)
        list[m_index] = *m_replaced;
    else
        list.erase(list.begin() + std::ptrdiff_t(m_index));
    announce({ConstraintsChanged, m_designated.parts, {}});
}

ExcludeDirectionCommand::ExcludeDirectionCommand(Project* project, ExcludedDirection excluded, QUndoCommand* parent)
    : ProjectCommand(project, undoText("Exclude Direction"), parent), m_excluded(excluded)
{
}

void ExcludeDirectionCommand::redo()
{
    data().constraints.excluded.push_back(m_excluded);
    announce({ConstraintsChanged, {}, {}});
}

void ExcludeDirectionCommand::undo()
{
    data().constraints.excluded.pop_back();
    announce({ConstraintsChanged, {}, {}});
}

RemoveConstraintCommand::RemoveConstraintCommand(Project* project, Kind kind, std::size_t index, QUndoCommand* parent)
    : ProjectCommand(project, undoText("Remove Constraint"), parent), m_kind(kind), m_index(index)
{
    if (kind == Kind::Designated)
        m_designated = project->data().constraints.designated.at(index);
    else
        m_excluded = project->data().constraints.excluded.at(index);
}

void RemoveConstraintCommand::redo()
{
    PlanningConstraints& c = data().constraints;
    if (m_kind == Kind::Designated)
        c.designated.erase(c.designated.begin() + std::ptrdiff_t(m_index));
    else
        c.excluded.erase(c.excluded.begin() + std::ptrdiff_t(m_index));
    announce({ConstraintsChanged, m_designated ? m_designated->parts : std::vector<std::uint32_t>(), {}});
}

void RemoveConstraintCommand::undo()
{
    PlanningConstraints& c = data().constraints;
    if (m_kind == Kind::Designated)
        c.designated.insert(c.designated.begin() + std::ptrdiff_t(m_index), *m_designated);
    else
        c.excluded.insert(c.excluded.begin() + std::ptrdiff_t(m_index), *m_excluded);
    announce({ConstraintsChanged, m_designated ? m_designated->parts : std::vector<std::uint32_t>(), {}});
}

SetTargetsCommand::SetTargetsCommand(Project* project, std::vector<std::uint32_t> targets, QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Set %n Target(s)", int(targets.size())), std::move(targets),
                         CommandId::NoMerge, parent)
{
}

std::vector<std::uint32_t> SetTargetsCommand::get(const ProjectData& data) const
{
    return data.constraints.targets;
}

void SetTargetsCommand::set(ProjectData& data, std::vector<std::uint32_t> value) const
{
    std::sort(value.begin(), value.end());
    value.erase(std::unique(value.begin(), value.end()), value.end());
    data.constraints.targets = std::move(value);
}

ProjectChange SetTargetsCommand::change() const
{
    return {TargetsChanged, {}, {}};
}

bool SetTargetsCommand::sameTarget(const ChangeValueCommand&) const
{
    return false;
}

SetConstraintEnabledCommand::SetConstraintEnabledCommand(Project* project, ConstraintKind kind, std::size_t item,
                                                         bool enabled, QUndoCommand* parent)
    : ChangeValueCommand(project, enabled ? undoText("Enable Constraint") : undoText("Disable Constraint"), enabled,
                         CommandId::NoMerge, parent),
      m_kind(kind), m_item(item)
{
}

bool SetConstraintEnabledCommand::isEnabled(const ProjectData& data, ConstraintKind kind, std::size_t item)
{
    switch (kind) {
    case ConstraintKind::Partition:
        return data.partitions.at(item).enabled;
    case ConstraintKind::Designated:
        return data.constraints.designated.at(item).enabled;
    case ConstraintKind::Excluded:
        return data.constraints.excluded.at(item).enabled;
    case ConstraintKind::Targets:
        return data.constraints.targetsEnabled;
    case ConstraintKind::Base:
        return data.planning.baseEnabled;
    }
    return true;
}

void SetConstraintEnabledCommand::set(ProjectData& data, bool value) const
{
    switch (m_kind) {
    case ConstraintKind::Partition:
        data.partitions.at(m_item).enabled = value;
        break;
    case ConstraintKind::Designated:
        data.constraints.designated.at(m_item).enabled = value;
        break;
    case ConstraintKind::Excluded:
        data.constraints.excluded.at(m_item).enabled = value;
        break;
    case ConstraintKind::Targets:
        data.constraints.targetsEnabled = value;
        break;
    case ConstraintKind::Base:
        data.planning.baseEnabled = value;
        break;
    }
}

ProjectChange SetConstraintEnabledCommand::change() const
{
    switch (m_kind) {
    case ConstraintKind::Partition:
        return {PartitionsChanged, project()->data().partitions.at(m_item).parts, {}};
    case ConstraintKind::Designated:
        return {ConstraintsChanged, project()->data().constraints.designated.at(m_item).parts, {}};
    case ConstraintKind::Excluded:
        return {ConstraintsChanged, {}, {}};
    case ConstraintKind::Targets:
        return {TargetsChanged, {}, {}};
    case ConstraintKind::Base:
        return {PlanningSettingsChanged, {}, {}};
    }
    return {ConstraintsChanged, {}, {}};
}

bool SetConstraintEnabledCommand::sameTarget(const ChangeValueCommand&) const
{
    return false;  // never merges: each switch is a step of its own
}

PropagateConstraintCommand::PropagateConstraintCommand(Project* project, const std::vector<Partition>& recurrences)
    : QUndoCommand(undoText("Propagate Fuse to %n Recurrence(s)", int(recurrences.size())))
{
    for (const Partition& p : recurrences)
        new FusePartsCommand(project, p, this);
}

PropagateConstraintCommand::PropagateConstraintCommand(Project* project,
                                                       const std::vector<DesignatedMotion>& recurrences)
    : QUndoCommand(undoText("Propagate Removal Action to %n Recurrence(s)", int(recurrences.size())))
{
    for (const DesignatedMotion& recurrence : recurrences)
        new DesignateMotionCommand(project, recurrence, this);
}

SplitStackCommand::SplitStackCommand(Project* project, const std::vector<Partition>& partitions)
    : QUndoCommand(undoText("Split Stack into %n Partition(s)", int(partitions.size())))
{
    for (const Partition& p : partitions)
        new FusePartsCommand(project, p, this);
}

}  // namespace unbolt::model
