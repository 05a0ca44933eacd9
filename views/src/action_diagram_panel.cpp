// Action diagrams (see action_diagram_panel.h).
#include "unbolt/views/action_diagram_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

namespace unbolt::views {
namespace {
constexpr int kDefaultGroupSize = 3;
constexpr int kMaxGroupSize = 8;
}  // namespace

ActionDiagramPanel::ActionDiagramPanel(CurrentStep* current, QWidget* parent) : SequenceViewPanel(current, parent)
{
    m_groupLabel = new QLabel(this);
    m_groupSize = new QSpinBox(this);
    m_groupSize->setObjectName(QStringLiteral("actionDiagramGroupSize"));
    m_groupSize->setRange(1, kMaxGroupSize);
    m_groupSize->setValue(kDefaultGroupSize);
    m_groupLabel->setBuddy(m_groupSize);
    m_label = new QLabel(this);
    m_animate = new QPushButton(this);
    m_animate->setObjectName(QStringLiteral("animateStepsButton"));
    controls()->addWidget(m_groupLabel);
    controls()->addWidget(m_groupSize);
    controls()->addWidget(m_label, 1);
    controls()->addWidget(m_animate);
    connect(m_groupSize, &QSpinBox::valueChanged, this, [this] {
        m_framedFirst = std::size_t(-1);
        refresh();
    });
    connect(m_animate, &QPushButton::clicked, this, &ActionDiagramPanel::progressiveAnimationRequested);
    retranslateUi();
    presentationChanged();
}

std::size_t ActionDiagramPanel::groupSize() const
{
    return std::size_t(m_groupSize->value());
}

void ActionDiagramPanel::setGroupSize(std::size_t size)
{
    m_groupSize->setValue(int(size));
}

std::size_t ActionDiagramPanel::firstStep() const
{
    const std::size_t index = currentStep()->index().value_or(0);
    return index - index % groupSize();
}

std::size_t ActionDiagramPanel::stepCount() const
{
    const std::size_t n = presentation().size();
    return firstStep() >= n ? 0 : std::min(groupSize(), n - firstStep());
}

void ActionDiagramPanel::presentationChanged()
{
    m_framedFirst = std::size_t(-1);
    refresh();
}

void ActionDiagramPanel::refresh()
{
    const std::size_t first = firstStep();
    const std::size_t count = stepCount();
    SequencePicture picture = actionDiagramPicture(assembly(), presentation(), first, count);
    canvas()->setPicture(std::move(picture));
    if (first != m_framedFirst) {  // a new group: frame it; the same one keeps the user's camera
        canvas()->frame();
        m_framedFirst = first;
    }
    if (count == 0)
        m_label->clear();
    else if (count == 1)
        m_label->setText(stepText(first));
    else
        m_label->setText(tr("Steps %1–%2 of %3").arg(first + 1).arg(first + count).arg(presentation().size()));
}

void ActionDiagramPanel::retranslateUi()
{
    m_groupLabel->setText(tr("&Steps per diagram:"));
    m_animate->setText(tr("&Animate Steps"));
    m_animate->setToolTip(tr("Shows each step of the diagram moving, one after another"));
    refresh();
}

}  // namespace unbolt::views
