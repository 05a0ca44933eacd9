// The project document (see project.h).
#include "unbolt/model/project.h"

#include "unbolt/model/project_file.h"
#include "unbolt/model/step_authoring.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>

namespace unbolt::model {

Project::Project(QObject* parent) : QObject(parent)
{
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

Project::~Project() = default;

void Project::announce(const ProjectChange& change)
{
    if (change.what & (ModelChanged | BlockingChanged | SequenceChanged | StepEditsChanged | PartNamesChanged))
        m_authored.reset();
    emit changed(change);
}

void Project::setFilePath(const QString& path)
{
    if (path == m_filePath)
        return;
    m_filePath = path;
    emit filePathChanged(path);
}

void Project::reset(ProjectData data, const QString& filePath)
{
    m_undoStack.clear();
    m_data = std::move(data);
    setFilePath(filePath);
    announce({EverythingChanged, {}, {}});
}

void Project::open(const QString& path)
{
    reset(readProjectFile(path), QFileInfo(path).absoluteFilePath());
}

void Project::save()
{
    if (m_filePath.isEmpty())
        throw ProjectFileError(tr("The project has no file yet: use Save As.").toStdString());
    saveAs(m_filePath);
}

void Project::saveAs(const QString& path)
{
    const QString target = QFileInfo(path).absoluteFilePath();
    const QString previousRecovery = recoveryPath();
    if (!m_filePath.isEmpty() && QFileInfo::exists(m_filePath))
        saveProjectFileAs(m_filePath, target, m_data);
    else
        saveProjectFile(target, m_data);
    setFilePath(target);
    m_undoStack.setClean();
    QFile::remove(previousRecovery);
    QFile::remove(recoveryPath());
}

QString Project::recoveryPath() const
{
    if (!m_filePath.isEmpty())
        return recoveryPathFor(m_filePath);
    const QString folder = m_unsavedRecoveryFolder.isEmpty() ? QDir::tempPath() : m_unsavedRecoveryFolder;
    return QDir(folder).filePath(QStringLiteral("untitled.unbolt.recovery"));
}

void Project::autosave()
{
    if (isModified())
        writeRecoveryFile(recoveryPath(), m_filePath, m_data);
}

void Project::discardRecovery()
{
    QFile::remove(recoveryPath());
}

QString Project::pendingRecovery(const QString& projectPath)
{
    const QString path = recoveryPathFor(projectPath);
    return QFileInfo::exists(path) ? path : QString();
}

void Project::recover(const QString& recoveryPath)
{
    RecoveredProject recovered = readRecoveryFile(recoveryPath);
    reset(std::move(recovered.data), recovered.basePath);
    m_undoStack.resetClean();  // never clean: the recovered edits are not in any project file
}

void Project::installComputedSequence(std::optional<PlanResult> sequence)
{
    m_data.sequence = std::move(sequence);
    announce({SequenceChanged, {}, {}});
}

const AuthoredSequence& Project::authoredSequence() const
{
    if (!m_authored)
        m_authored = std::make_shared<const AuthoredSequence>(model::authoredSequence(m_data));
    return *m_authored;
}

QString Project::partitionProblem(const std::vector<std::uint32_t>& parts) const
{
    if (parts.size() < 2)
        return tr("A partition needs at least two parts.");
    if (!std::is_sorted(parts.begin(), parts.end()) || std::adjacent_find(parts.begin(), parts.end()) != parts.end() ||
        parts.back() >= m_data.assembly.parts.size())
        return tr("The parts of a partition must be distinct parts of the assembly.");
    for (const Partition& p : m_data.partitions) {
        std::vector<std::uint32_t> common;
        std::set_intersection(parts.begin(), parts.end(), p.parts.begin(), p.parts.end(), std::back_inserter(common));
        if (common == parts && p.parts == parts)
            return tr("These parts are already fused as \"%1\".").arg(p.name);
        if (!common.empty() && common != parts && common != p.parts)
            return tr("The parts cross the partition \"%1\": select all of it or none.").arg(p.name);
    }
    return {};
}

}  // namespace unbolt::model
