// Edits of parts and partitions as the parts tree shows them: rename, colour, visibility.
#pragma once

#include "unbolt/model/project_command.h"

#include <array>

namespace unbolt::model {

class RenamePartCommand : public ChangeValueCommand<QString> {
public:
    RenamePartCommand(Project* project, std::uint32_t part, const QString& name, QUndoCommand* parent = nullptr);

protected:
    QString get(const ProjectData& data) const override;
    void set(ProjectData& data, QString value) const override;
    ProjectChange change() const override;
    bool sameTarget(const ChangeValueCommand& other) const override;

private:
    std::uint32_t m_part;
};

class RenamePartitionCommand : public ChangeValueCommand<QString> {
public:
    RenamePartitionCommand(Project* project, std::size_t partition, const QString& name,
                           QUndoCommand* parent = nullptr);

protected:
    QString get(const ProjectData& data) const override;
    void set(ProjectData& data, QString value) const override;
    ProjectChange change() const override;
    bool sameTarget(const ChangeValueCommand& other) const override;

private:
    std::size_t m_partition;
};

using Colour = std::array<float, 4>;

// One colour for several parts; dragging a colour picker merges into one step.
class SetPartColourCommand : public ChangeValueCommand<std::vector<Colour>> {
public:
    SetPartColourCommand(Project* project, std::vector<std::uint32_t> parts, const Colour& colour,
                         QUndoCommand* parent = nullptr);

protected:
    std::vector<Colour> get(const ProjectData& data) const override;
    void set(ProjectData& data, std::vector<Colour> value) const override;
    ProjectChange change() const override;
    bool sameTarget(const ChangeValueCommand& other) const override;

private:
    std::vector<std::uint32_t> m_parts;
};

// Shows or hides several parts (a partition's members, a selection).
class SetPartVisibilityCommand : public ChangeValueCommand<std::vector<char>> {
public:
    SetPartVisibilityCommand(Project* project, std::vector<std::uint32_t> parts, bool visible,
                             QUndoCommand* parent = nullptr);

protected:
    std::vector<char> get(const ProjectData& data) const override;
    void set(ProjectData& data, std::vector<char> value) const override;
    ProjectChange change() const override;
    bool sameTarget(const ChangeValueCommand& other) const override;

private:
    std::vector<std::uint32_t> m_parts;
};

}  // namespace unbolt::model
