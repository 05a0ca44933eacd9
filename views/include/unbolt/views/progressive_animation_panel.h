// Progressive animation (paper §4.2, Fig. 10d): the current step's motion animated on a loop
// until the user goes on to the next step (or back); a small moving part gets a halo and an
// automatic close-up inset, so a screw is never lost in a big model.
#pragma once

#include "unbolt/views/sequence_view_panel.h"

class QLabel;
class QTimer;
class QToolButton;

namespace unbolt::views {

class ProgressiveAnimationPanel : public SequenceViewPanel {
    Q_OBJECT
public:
    explicit ProgressiveAnimationPanel(CurrentStep* current, QWidget* parent = nullptr);

    // Time within the loop of the current step: [0, 1] the motion, then a short rest.
    double motionTime() const;
    void setMotionTime(double t);
    bool isPlaying() const;
    void setPlaying(bool playing);
    void refresh() override;

protected:
    void presentationChanged() override;
    void retranslateUi() override;
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void tick();
    void reframe();

    QToolButton* m_previous;
    QToolButton* m_play;
    QToolButton* m_next;
    QLabel* m_label;
    QTimer* m_timer;
    double m_phase = 0;  // [0, 1 + rest)
    bool m_playing = true;
    std::optional<std::size_t> m_framed;
};

}  // namespace unbolt::views
