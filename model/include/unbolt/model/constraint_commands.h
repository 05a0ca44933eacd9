// Edits of the planning constraints (DESIGN.md §5): fuse and collapse partitions, designate a
// removal action or a cascaded path, exclude a direction, set the targets, and the two edits
// that apply a computed result in one step: propagating a constraint to recurrences and
// splitting a stack (computed by constraint_propagation.h and split_stack.h; these take their
// results).
#pragma once

#include "unbolt/model/project_command.h"

namespace unbolt::model {

// The kinds of constraint the user adds (the rows of ConstraintListModel).
enum class ConstraintKind { Partition, Designated, Excluded, Targets, Base };

// Adds a partition; Project::partitionProblem() must have accepted its parts.
class FusePartsCommand : public ProjectCommand {
public:
    FusePartsCommand(Project* project, Partition partition, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    const Partition& partition() const { return m_partition; }  // for "propagate the last constraint"

private:
    Partition m_partition;
};

// Removes a partition again: its members move on their own (or as their inner partitions).
class CollapsePartitionCommand : public ProjectCommand {
public:
    CollapsePartitionCommand(Project* project, std::size_t partition, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    std::size_t m_index;
    Partition m_partition;
};

// Gives a unit (one part or a partition's members, sorted) its removal motion, replacing the
// one it had; a Path motion is a cascaded path the user drew.
class DesignateMotionCommand : public ProjectCommand {
public:
    DesignateMotionCommand(Project* project, DesignatedMotion designated, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    const DesignatedMotion& designated() const { return m_designated; }

private:
    DesignatedMotion m_designated;
    std::optional<DesignatedMotion> m_replaced;
    std::size_t m_index = 0;
};

class ExcludeDirectionCommand : public ProjectCommand {
public:
    ExcludeDirectionCommand(Project* project, ExcludedDirection excluded, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    ExcludedDirection m_excluded;
};

// Removes a designated motion or an excluded direction.
class RemoveConstraintCommand : public ProjectCommand {
public:
    enum class Kind { Designated, Excluded };
    RemoveConstraintCommand(Project* project, Kind kind, std::size_t index, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Kind m_kind;
    std::size_t m_index;
    std::optional<DesignatedMotion> m_designated;
    std::optional<ExcludedDirection> m_excluded;
};

class SetTargetsCommand : public ChangeValueCommand<std::vector<std::uint32_t>> {
public:
    SetTargetsCommand(Project* project, std::vector<std::uint32_t> targets, QUndoCommand* parent = nullptr);

protected:
    std::vector<std::uint32_t> get(const ProjectData& data) const override;
    void set(ProjectData& data, std::vector<std::uint32_t> value) const override;
    ProjectChange change() const override;
    bool sameTarget(const ChangeValueCommand& other) const override;
};

// Switches one constraint on or off: it stays in the project and its file, but the planner is
// given only the constraints switched on (ProjectData::planConstraints). `item` indexes the
// partitions, designated motions or excluded directions; the targets and the base are one each.
class SetConstraintEnabledCommand : public ChangeValueCommand<bool> {
public:
    SetConstraintEnabledCommand(Project* project, ConstraintKind kind, std::size_t item, bool enabled,
                                QUndoCommand* parent = nullptr);
    static bool isEnabled(const ProjectData& data, ConstraintKind kind, std::size_t item);

protected:
    bool get(const ProjectData& data) const override { return isEnabled(data, m_kind, m_item); }
    void set(ProjectData& data, bool value) const override;
    ProjectChange change() const override;
    bool sameTarget(const ChangeValueCommand& other) const override;

private:
    ConstraintKind m_kind;
    std::size_t m_item;
};

// Sets the constraint of one unit on every recurrence of its constellation, as one step:
// either the same fuse on each recurrence's parts or each recurrence's designated motion
// (propagatedFuse, propagatedMotion). Undo takes them all back in reverse order.
class PropagateConstraintCommand : public QUndoCommand {
public:
    PropagateConstraintCommand(Project* project, const std::vector<Partition>& recurrences);
    PropagateConstraintCommand(Project* project, const std::vector<DesignatedMotion>& recurrences);
};

// Splits a stack assembly into the partitions the split-stack operator computed
// (SplitStack::partitions), as one step.
class SplitStackCommand : public QUndoCommand {
public:
    SplitStackCommand(Project* project, const std::vector<Partition>& partitions);
};

}  // namespace unbolt::model
