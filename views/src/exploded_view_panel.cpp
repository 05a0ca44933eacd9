// The exploded view (see exploded_view_panel.h).
#include "unbolt/views/exploded_view_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <QVariantAnimation>

namespace unbolt::views {
namespace {
constexpr int kSliderSteps = 100;
constexpr int kAnimationMs = 700;
}  // namespace

ExplodedViewPanel::ExplodedViewPanel(CurrentStep* current, QWidget* parent) : SequenceViewPanel(current, parent)
{
    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setObjectName(QStringLiteral("explodeSlider"));
    m_slider->setRange(0, kSliderSteps);
    m_slider->setValue(kSliderSteps);
    m_animate = new QPushButton(this);
    m_animate->setObjectName(QStringLiteral("explodeButton"));
    controls()->addWidget(m_animate);
    controls()->addWidget(m_slider, 1);
    m_animation = new QVariantAnimation(this);
    m_animation->setDuration(kAnimationMs);
    m_animation->setEasingCurve(QEasingCurve::InOutCubic);
    connect(m_animation, &QVariantAnimation::valueChanged, this,
            [this](const QVariant& value) { m_slider->setValue(int(std::lround(value.toDouble() * kSliderSteps))); });
    connect(m_slider, &QSlider::valueChanged, this, [this] {
        refresh();
        retranslateUi();  // the button says what it will do
    });
    connect(m_slider, &QSlider::sliderPressed, m_animation, &QVariantAnimation::stop);
    connect(m_animate, &QPushButton::clicked, this, [this] { animateTo(amount() < 0.5); });

    // More than the view can show clearly: say so, offer fast-forward.
    m_notice = new QWidget(this);
    m_notice->hide();  // until showPage() puts it in place of the canvas
    m_noticeText = new QLabel(m_notice);
    m_noticeText->setWordWrap(true);
    m_noticeText->setAlignment(Qt::AlignCenter);
    m_fastForward = new QPushButton(m_notice);
    m_fastForward->setObjectName(QStringLiteral("useFastForwardButton"));
    m_showAnyway = new QPushButton(m_notice);
    auto* noticeLayout = new QVBoxLayout(m_notice);
    noticeLayout->addStretch();
    noticeLayout->addWidget(m_noticeText);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch();
    buttons->addWidget(m_fastForward);
    buttons->addWidget(m_showAnyway);
    buttons->addStretch();
    noticeLayout->addLayout(buttons);
    noticeLayout->addStretch();
    connect(m_fastForward, &QPushButton::clicked, this, &ExplodedViewPanel::fastForwardRequested);
    connect(m_showAnyway, &QPushButton::clicked, this, [this] {
        m_shownAnyway = true;
        presentationChanged();
    });
    connect(canvas(), &SequenceCanvas::partClicked, this, &ExplodedViewPanel::partClicked);
    retranslateUi();
    presentationChanged();
}

double ExplodedViewPanel::amount() const
{
    return double(m_slider->value()) / kSliderSteps;
}

void ExplodedViewPanel::setAmount(double amount)
{
    m_animation->stop();
    m_slider->setValue(int(std::lround(std::clamp(amount, 0.0, 1.0) * kSliderSteps)));
}

void ExplodedViewPanel::animateTo(bool exploded)
{
    m_animation->stop();
    m_animation->setStartValue(amount());
    m_animation->setEndValue(exploded ? 1.0 : 0.0);
    m_animation->start();
}

bool ExplodedViewPanel::isTooLarge() const
{
    return presentation().size() > kMaxSteps || presentation().directionCount() > kMaxDirections;
}

void ExplodedViewPanel::presentationChanged()
{
    retranslateUi();
    if (isTooLarge() && !m_shownAnyway) {
        showPage(m_notice);
        return;
    }
    showCanvas();
    // Frame the fully exploded view once, so the slider does not move the camera.
    canvas()->setPicture(explodedPicture(assembly(), presentation(), 1.0));
    canvas()->frame();
    refresh();
}

void ExplodedViewPanel::refresh()
{
    SequencePicture picture = explodedPicture(assembly(), presentation(), amount());
    if (const std::optional<std::size_t> index = currentStep()->index(); index && *index < presentation().size())
        picture.emphasised = presentation().step(*index).parts;
    canvas()->setPicture(std::move(picture));
}

void ExplodedViewPanel::partClicked(std::uint32_t part)
{
    if (const std::optional<std::size_t> step = presentation().stepMoving(part)) {
        currentStep()->setIndex(step);
        emit actionDiagramRequested();
    }
}

void ExplodedViewPanel::retranslateUi()
{
    m_animate->setText(amount() < 0.5 ? tr("Explode") : tr("Collapse"));
    m_slider->setToolTip(tr("How far the parts are apart"));
    m_noticeText->setText(tr("This sequence has %1 steps in %2 directions: an exploded view shows up to %3 steps "
                             "and %4 directions clearly. Fast-forward shows it over time.")
                              .arg(presentation().size())
                              .arg(presentation().directionCount())
                              .arg(kMaxSteps)
                              .arg(kMaxDirections));
    m_fastForward->setText(tr("Show Fast-Forward"));
    m_showAnyway->setText(tr("Show Exploded View Anyway"));
}

}  // namespace unbolt::views
