// The base of every edit of a Project, the command ids (one enum, for merging) and the generic
// "change value" command that swaps an old and a new value, merges repeated edits of the same
// thing and marks itself obsolete when a merge comes back to the original value.
#pragma once

#include "unbolt/model/project.h"

#include <QCoreApplication>
#include <QUndoCommand>

namespace unbolt::model {

enum class CommandId : int {
    NoMerge = -1,  // QUndoCommand's "never merges"
    RenamePart = 1,
    RenamePartition,
    PartColour,
    PartVisibility,
    StepTitle,
    StepNotes,
    PreprocessingSettings,
    PlanningSettings,
};

// Command texts, in one translation context with %n plurals.
inline QString undoText(const char* text, int n = -1)
{
    return QCoreApplication::translate("Undo Commands", text, nullptr, n);
}

class ProjectCommand : public QUndoCommand {
public:
    ProjectCommand(Project* project, const QString& text, QUndoCommand* parent = nullptr)
        : QUndoCommand(text, parent), m_project(project)
    {
    }

protected:
    ProjectData& data() const { return m_project->m_data; }
    void announce(const ProjectChange& change) const { m_project->announce(change); }
    Project* project() const { return m_project; }

private:
    Project* m_project;
};

// Swaps the value that get()/set() reach with the one it holds: redo and undo are one swap.
// Commands with the same id() and target merge; the first keeps the original value.
template <typename Value>
class ChangeValueCommand : public ProjectCommand {
public:
    ChangeValueCommand(Project* project, const QString& text, Value value, CommandId id, QUndoCommand* parent = nullptr)
        : ProjectCommand(project, text, parent), m_value(std::move(value)), m_id(id)
    {
    }
    int id() const override { return int(m_id); }
    void redo() override { swap(); }
    void undo() override { swap(); }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* o = dynamic_cast<const ChangeValueCommand*>(other);
        if (!o || o->id() != id() || !sameTarget(*o))
            return false;
        setObsolete(get(data()) == m_value);
        return true;
    }

protected:
    virtual Value get(const ProjectData& data) const = 0;
    virtual void set(ProjectData& data, Value value) const = 0;
    virtual ProjectChange change() const = 0;
    virtual bool sameTarget(const ChangeValueCommand& other) const = 0;

private:
    void swap()
    {
        Value current = get(data());
        set(data(), std::move(m_value));
        m_value = std::move(current);
        announce(change());
    }
    Value m_value;
    CommandId m_id;
};

}  // namespace unbolt::model
