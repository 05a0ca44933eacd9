// The 3D exploded view (paper §4.2, Fig. 10a): every part offset along its removal path, spaced
// by sequence depth, with a slider and an animated explode/collapse. For sequences of more than
// 40 steps or 6 directions it says so and offers fast-forward instead. Clicking a part makes its
// step current and asks for its action diagram.
#pragma once

#include "unbolt/views/sequence_view_panel.h"

class QLabel;
class QPushButton;
class QSlider;
class QVariantAnimation;

namespace unbolt::views {

class ExplodedViewPanel : public SequenceViewPanel {
    Q_OBJECT
public:
    static constexpr std::size_t kMaxSteps = 40;
    static constexpr int kMaxDirections = 6;

    explicit ExplodedViewPanel(CurrentStep* current, QWidget* parent = nullptr);

    double amount() const;          // 0 assembled … 1 exploded
    void setAmount(double amount);  // stops an animation
    // Animates to exploded (true) or collapsed (false).
    void animateTo(bool exploded);
    bool isTooLarge() const;  // more steps or directions than an exploded view can show
    void refresh() override;

signals:
    void fastForwardRequested();
    void actionDiagramRequested();

protected:
    void presentationChanged() override;
    void retranslateUi() override;

private:
    void partClicked(std::uint32_t part);

    QSlider* m_slider;
    QPushButton* m_animate;
    QVariantAnimation* m_animation;
    QWidget* m_notice;
    QLabel* m_noticeText;
    QPushButton* m_fastForward;
    QPushButton* m_showAnyway;
    bool m_shownAnyway = false;
};

}  // namespace unbolt::views
