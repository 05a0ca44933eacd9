// Fast-forward (see fast_forward_panel.h).
#include "unbolt/views/fast_forward_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

#include <cmath>

namespace unbolt::views {
namespace {
constexpr int kTicksPerStep = 100;
constexpr int kFrameMs = 33;
constexpr double kSpeeds[] = {0.5, 1.0, 2.0, 4.0, 8.0};  // steps per second
constexpr int kDefaultSpeed = 2;
}  // namespace

FastForwardPanel::FastForwardPanel(CurrentStep* current, QWidget* parent) : SequenceViewPanel(current, parent)
{
    m_play = new QToolButton(this);
    m_play->setObjectName(QStringLiteral("fastForwardPlay"));
    m_play->setCheckable(true);
    m_speed = new QComboBox(this);
    m_speed->setObjectName(QStringLiteral("fastForwardSpeed"));
    for (double speed : kSpeeds)
        m_speed->addItem(QString(), speed);
    m_speed->setCurrentIndex(kDefaultSpeed);
    m_scrub = new QSlider(Qt::Horizontal, this);
    m_scrub->setObjectName(QStringLiteral("fastForwardScrub"));
    m_label = new QLabel(this);
    controls()->addWidget(m_play);
    controls()->addWidget(m_speed);
    controls()->addWidget(m_scrub, 1);
    controls()->addWidget(m_label);
    m_timer = new QTimer(this);
    m_timer->setInterval(kFrameMs);
    connect(m_timer, &QTimer::timeout, this, &FastForwardPanel::tick);
    connect(m_play, &QToolButton::toggled, this, [this](bool on) { on ? play() : pause(); });
    connect(m_scrub, &QSlider::valueChanged, this, [this](int value) {
        if (std::lround(m_time * kTicksPerStep) != value)
            setTime(double(value) / kTicksPerStep);
    });
    connect(m_scrub, &QSlider::sliderPressed, this, [this] {
        if (isPlaying())
            m_play->setChecked(false);
    });
    connect(currentStep(), &CurrentStep::indexChanged, this, &FastForwardPanel::stepChanged);
    retranslateUi();
    presentationChanged();
}

double FastForwardPanel::speed() const
{
    return m_speed->currentData().toDouble();
}

bool FastForwardPanel::isPlaying() const
{
    return m_timer->isActive();
}

void FastForwardPanel::play()
{
    if (presentation().empty())
        return;
    if (m_time >= double(presentation().size()))
        setTime(0);  // from the start again
    m_timer->start();
    const QSignalBlocker blocker(m_play);
    m_play->setChecked(true);
    retranslateUi();
}

void FastForwardPanel::pause()
{
    m_timer->stop();
    {
        const QSignalBlocker blocker(m_play);
        m_play->setChecked(false);
    }
    retranslateUi();
    if (presentation().empty())
        return;
    const auto index = std::min(std::size_t(m_time), presentation().size() - 1);
    m_settingStep = true;
    currentStep()->setIndex(index);
    m_settingStep = false;
    emit actionDiagramRequested();
}

void FastForwardPanel::tick()
{
    const double end = double(presentation().size());
    setTime(std::min(end, m_time + speed() * kFrameMs / 1000.0));
    if (m_time >= end)
        pause();
}

void FastForwardPanel::setTime(double time)
{
    m_time = std::clamp(time, 0.0, double(presentation().size()));
    {
        const QSignalBlocker blocker(m_scrub);
        m_scrub->setValue(int(std::lround(m_time * kTicksPerStep)));
    }
    refresh();
}

void FastForwardPanel::stepChanged()
{
    // Another view chose a step: show its start, unless playing or this panel chose it.
    if (m_settingStep || isPlaying())
        return;
    if (const std::optional<std::size_t> index = currentStep()->index())
        setTime(double(*index));
}

void FastForwardPanel::presentationChanged()
{
    m_timer->stop();  // a new sequence starts paused, without asking for a diagram
    {
        const QSignalBlocker blocker(m_play);
        m_play->setChecked(false);
    }
    m_scrub->setRange(0, int(presentation().size()) * kTicksPerStep);
    canvas()->setPicture(fastForwardPicture(assembly(), presentation(), 0));
    // The assembly fills the view; parts fly out of it as they leave.
    canvas()->frame(model::worldBoundingBox(assembly()));
    const std::optional<std::size_t> index = currentStep()->index();
    setTime(index ? double(*index) : 0.0);
    retranslateUi();
}

void FastForwardPanel::refresh()
{
    canvas()->setPicture(fastForwardPicture(assembly(), presentation(), m_time));
    if (!presentation().empty())
        m_label->setText(stepText(std::min(std::size_t(m_time), presentation().size() - 1)));
}

void FastForwardPanel::retranslateUi()
{
    const bool playing = isPlaying();
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    m_play->setToolTip(playing ? tr("Pause (shows the step's action diagram)") : tr("Play"));
    for (int i = 0; i < m_speed->count(); ++i)
        m_speed->setItemText(i, tr("%1×").arg(QLocale().toString(kSpeeds[i])));
    m_speed->setToolTip(tr("Steps per second"));
    m_scrub->setToolTip(tr("Scrub through the sequence"));
    refresh();
}

}  // namespace unbolt::views
