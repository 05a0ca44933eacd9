// The current step of the sequence views (see current_step.h).
#include "unbolt/views/current_step.h"

#include "unbolt/model/project.h"
#include "unbolt/model/step_authoring.h"

namespace unbolt::views {

CurrentStep::CurrentStep(model::Project* project, QObject* parent) : QObject(parent), m_project(project)
{
    connect(project, &model::Project::changed, this, &CurrentStep::projectChanged);
    rebuild(model::PresentationOrder::Disassembly);
}

void CurrentStep::projectChanged(const model::ProjectChange& change)
{
    if (change.what & (model::ModelChanged | model::SequenceChanged | model::StepEditsChanged))
        rebuild(order());
}

void CurrentStep::rebuild(model::PresentationOrder order)
{
    // Which plan step was current, so that it stays current in the new presentation.
    std::optional<std::size_t> planStep;
    if (m_index)
        planStep = m_presentation.step(*m_index).planStep;
    const model::ProjectData& data = m_project->data();
    // The steps as the author arranged them: groups that share a motion move as one.
    m_presentation = data.sequence ? model::StepPresentation(data.assembly, m_project->authoredSequence().plan, order)
                                   : model::StepPresentation();
    const std::optional<std::size_t> old = m_index;
    m_index = planStep ? m_presentation.stepOfPlanStep(*planStep) : std::nullopt;
    emit presentationChanged();
    if (m_index != old)
        emit indexChanged();
}

void CurrentStep::setIndex(std::optional<std::size_t> index)
{
    if (index && *index >= m_presentation.size())
        index.reset();
    if (index == m_index)
        return;
    m_index = index;
    emit indexChanged();
}

std::optional<model::StepKey> CurrentStep::authoredKey() const
{
    if (!m_index)
        return std::nullopt;
    const model::AuthoredSequence& authored = m_project->authoredSequence();
    const std::optional<std::size_t> step = authored.stepOfPresented(m_presentation.step(*m_index).planStep);
    if (!step || *step >= authored.steps.size())
        return std::nullopt;
    return authored.steps[*step].key;
}

void CurrentStep::next()
{
    if (m_presentation.empty())
        return;
    // No step yet means the first is shown: the next is the second.
    setIndex(std::min(m_index.value_or(0) + 1, m_presentation.size() - 1));
}

void CurrentStep::previous()
{
    if (m_presentation.empty())
        return;
    setIndex(m_index && *m_index > 0 ? *m_index - 1 : 0);
}

void CurrentStep::setOrder(model::PresentationOrder order)
{
    if (order != this->order())
        rebuild(order);
}

}  // namespace unbolt::views
