// Part and partition edits (see part_commands.h).
#include "unbolt/model/part_commands.h"

namespace unbolt::model {

RenamePartCommand::RenamePartCommand(Project* project, std::uint32_t part, const QString& name, QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Rename Part"), name, CommandId::RenamePart, parent), m_part(part)
{
}

QString RenamePartCommand::get(const ProjectData& data) const
{
    return data.assembly.parts[m_part].name;
}

void RenamePartCommand::set(ProjectData& data, QString value) const
{
    data.assembly.parts[m_part].name = std::move(value);
}

ProjectChange RenamePartCommand::change() const
{
    return {PartNamesChanged, {m_part}, {}};
}

bool RenamePartCommand::sameTarget(const ChangeValueCommand& other) const
{
    return static_cast<const RenamePartCommand&>(other).m_part == m_part;
}

RenamePartitionCommand::RenamePartitionCommand(Project* project, std::size_t partition, const QString& name,
                                               QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Rename Partition"), name, CommandId::RenamePartition, parent),
      m_partition(partition)
{
}

QString RenamePartitionCommand::get(const ProjectData& data) const
{
    return data.partitions[m_partition].name;
}

void RenamePartitionCommand::set(ProjectData& data, QString value) const
{
    data.partitions[m_partition].name = std::move(value);
}

ProjectChange RenamePartitionCommand::change() const
{
    return {PartitionsChanged, {}, {}};
}

bool RenamePartitionCommand::sameTarget(const ChangeValueCommand& other) const
{
    return static_cast<const RenamePartitionCommand&>(other).m_partition == m_partition;
}

SetPartColourCommand::SetPartColourCommand(Project* project, std::vector<std::uint32_t> parts, const Colour& colour,
                                           QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Change Colour of %n Part(s)", int(parts.size())),
                         std::vector<Colour>(parts.size(), colour), CommandId::PartColour, parent),
      m_parts(std::move(parts))
{
}

std::vector<Colour> SetPartColourCommand::get(const ProjectData& data) const
{
    std::vector<Colour> colours;
    for (std::uint32_t p : m_parts)
        colours.push_back(data.assembly.parts[p].colour);
    return colours;
}

void SetPartColourCommand::set(ProjectData& data, std::vector<Colour> value) const
{
    for (std::size_t i = 0; i < m_parts.size(); ++i)
        data.assembly.parts[m_parts[i]].colour = value[i];
}

ProjectChange SetPartColourCommand::change() const
{
    return {PartColoursChanged, m_parts, {}};
}

bool SetPartColourCommand::sameTarget(const ChangeValueCommand& other) const
{
    return static_cast<const SetPartColourCommand&>(other).m_parts == m_parts;
}

SetPartVisibilityCommand::SetPartVisibilityCommand(Project* project, std::vector<std::uint32_t> parts, bool visible,
                                                   QUndoCommand* parent)
    : ChangeValueCommand(project,
                         visible ? undoText("Show %n Part(s)", int(parts.size()))
                                 : undoText("Hide %n Part(s)", int(parts.size())),
                         std::vector<char>(parts.size(), char(visible)), CommandId::NoMerge, parent),
      m_parts(std::move(parts))
{
}

std::vector<char> SetPartVisibilityCommand::get(const ProjectData& data) const
{
    std::vector<char> visible;
    for (std::uint32_t p : m_parts)
        visible.push_back(char(data.assembly.parts[p].visible));
    return visible;
}

void SetPartVisibilityCommand::set(ProjectData& data, std::vector<char> value) const
{
    for (std::size_t i = 0; i < m_parts.size(); ++i)
        data.assembly.parts[m_parts[i]].visible = value[i] != 0;
}

ProjectChange SetPartVisibilityCommand::change() const
{
    return {PartVisibilityChanged, m_parts, {}};
}

bool SetPartVisibilityCommand::sameTarget(const ChangeValueCommand&) const
{
    return false;
}

}  // namespace unbolt::model
