// The sequence views' common frame (see sequence_view_panel.h).
#include "unbolt/views/sequence_view_panel.h"

#include "panel_placeholder.h"
#include "unbolt/model/project.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace unbolt::views {

SequenceViewPanel::SequenceViewPanel(CurrentStep* current, QWidget* parent) : QWidget(parent), m_current(current)
{
    m_canvas = new SequenceCanvas(current->project(), this);
    m_placeholder = newPanelPlaceholder(this);
    m_stack = new QStackedWidget(this);
    m_stack->addWidget(m_placeholder);
    m_stack->addWidget(m_canvas);
    m_controls = new QHBoxLayout;
    m_controls->setContentsMargins(0, 0, 0, 0);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);
    layout->addWidget(m_stack, 1);
    layout->addLayout(m_controls);
    connect(current, &CurrentStep::presentationChanged, this, [this] {
        updatePlaceholder();
        presentationChanged();
    });
    connect(current, &CurrentStep::indexChanged, this, [this] { refresh(); });
    updatePlaceholder();
}

const model::Assembly& SequenceViewPanel::assembly() const
{
    return m_current->project()->assembly();
}

void SequenceViewPanel::showPage(QWidget* page)
{
    if (m_stack->indexOf(page) < 0)
        m_stack->addWidget(page);
    if (!presentation().empty())
        m_stack->setCurrentWidget(page);
}

void SequenceViewPanel::showCanvas()
{
    if (!presentation().empty())
        m_stack->setCurrentWidget(m_canvas);
}

void SequenceViewPanel::updatePlaceholder()
{
    const model::ProjectData& projectData = m_current->project()->data();
    if (!projectData.sequence || projectData.sequence->steps.empty()) {
        m_placeholder->setText(projectData.assembly.parts.empty() ? tr("No model yet. Import one with File ▸ Import…")
                               : !projectData.sequence ? tr("No sequence yet: preprocess and plan the model.")
                                                       : tr("The sequence has no steps."));
        m_stack->setCurrentWidget(m_placeholder);
        return;
    }
    if (m_stack->currentWidget() == m_placeholder)
        m_stack->setCurrentWidget(m_canvas);
}

void SequenceViewPanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange) {
        updatePlaceholder();
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

QString SequenceViewPanel::stepText(std::size_t index) const
{
    return tr("Step %1 of %2").arg(index + 1).arg(presentation().size());
}

}  // namespace unbolt::views
