// Progressive animation (see progressive_animation_panel.h).
#include "unbolt/views/progressive_animation_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

namespace unbolt::views {
namespace {
constexpr int kFrameMs = 33;
constexpr double kMotionSeconds = 1.6;
constexpr double kRest = 0.4;  // of a motion's duration, at the end of each loop
}  // namespace

ProgressiveAnimationPanel::ProgressiveAnimationPanel(CurrentStep* current, QWidget* parent)
    : SequenceViewPanel(current, parent)
{
    const auto button = [this](const char* name) {
        auto* b = new QToolButton(this);
        b->setObjectName(QLatin1String(name));
        controls()->addWidget(b);
        return b;
    };
    m_previous = button("previousStepButton");
    m_play = button("progressivePlay");
    m_next = button("nextStepButton");
    m_label = new QLabel(this);
    controls()->addWidget(m_label, 1);
    m_previous->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
    m_next->setIcon(style()->standardIcon(QStyle::SP_MediaSkipForward));
    m_timer = new QTimer(this);
    m_timer->setInterval(kFrameMs);
    connect(m_timer, &QTimer::timeout, this, &ProgressiveAnimationPanel::tick);
    connect(m_previous, &QToolButton::clicked, currentStep(), &CurrentStep::previous);
    connect(m_next, &QToolButton::clicked, currentStep(), &CurrentStep::next);
    connect(m_play, &QToolButton::clicked, this, [this] { setPlaying(!m_playing); });
    connect(currentStep(), &CurrentStep::indexChanged, this, [this] { m_phase = 0; });
    retranslateUi();
    presentationChanged();
}

double ProgressiveAnimationPanel::motionTime() const
{
    return std::min(m_phase, 1.0);
}

void ProgressiveAnimationPanel::setMotionTime(double t)
{
    m_phase = std::clamp(t, 0.0, 1.0);
    refresh();
}

bool ProgressiveAnimationPanel::isPlaying() const
{
    return m_playing;
}

void ProgressiveAnimationPanel::setPlaying(bool playing)
{
    m_playing = playing;
    if (playing && isVisible())
        m_timer->start();
    else
        m_timer->stop();
    retranslateUi();
}

void ProgressiveAnimationPanel::showEvent(QShowEvent* event)
{
    if (m_playing)
        m_timer->start();  // the loop runs only while it is seen
    SequenceViewPanel::showEvent(event);
}

void ProgressiveAnimationPanel::hideEvent(QHideEvent* event)
{
    m_timer->stop();
    SequenceViewPanel::hideEvent(event);
}

void ProgressiveAnimationPanel::tick()
{
    m_phase += kFrameMs / 1000.0 / kMotionSeconds;
    if (m_phase >= 1.0 + kRest)
        m_phase = 0;  // loop until the user goes on
    refresh();
}

void ProgressiveAnimationPanel::presentationChanged()
{
    m_framed.reset();
    m_phase = 0;
    refresh();
}

void ProgressiveAnimationPanel::reframe()
{
    const std::size_t index = currentStep()->index().value_or(0);
    if (index >= presentation().size() || m_framed == index)
        return;
    // The step's whole motion in view: what is present and where the unit goes.
    gpu::BoundingBox bounds = progressivePicture(assembly(), presentation(), index, 0.0).bounds;
    bounds.extend(progressivePicture(assembly(), presentation(), index, 1.0).bounds);
    canvas()->frame(bounds);
    m_framed = index;
}

void ProgressiveAnimationPanel::refresh()
{
    const std::size_t index = currentStep()->index().value_or(0);  // none yet: the first
    if (index >= presentation().size()) {
        m_label->clear();
        return;
    }
    reframe();
    canvas()->setPicture(progressivePicture(assembly(), presentation(), index, motionTime()));
    m_label->setText(stepText(index));
    m_previous->setEnabled(index > 0);
    m_next->setEnabled(index + 1 < presentation().size());
}

void ProgressiveAnimationPanel::retranslateUi()
{
    m_play->setIcon(style()->standardIcon(m_playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    m_play->setToolTip(m_playing ? tr("Pause") : tr("Play the step on a loop"));
    m_previous->setToolTip(tr("Previous step"));
    m_next->setToolTip(tr("Next step"));
    refresh();
}

}  // namespace unbolt::views
