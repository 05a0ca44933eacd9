// Fast-forward (paper §4.2, Fig. 10b): the whole (dis)assembly played quickly, step after step,
// with play/pause, speed and a scrub bar. Pausing makes the step shown current and asks for its
// action diagram.
#pragma once

#include "unbolt/views/sequence_view_panel.h"

class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace unbolt::views {

class FastForwardPanel : public SequenceViewPanel {
    Q_OBJECT
public:
    explicit FastForwardPanel(CurrentStep* current, QWidget* parent = nullptr);

    // Time in steps: [0, stepCount()]; step i runs from i to i + 1.
    double time() const { return m_time; }
    void setTime(double time);
    bool isPlaying() const;
    void play();
    void pause();          // makes the step shown current and asks for its action diagram
    double speed() const;  // steps per second
    void refresh() override;

signals:
    void actionDiagramRequested();

protected:
    void presentationChanged() override;
    void retranslateUi() override;

private:
    void tick();
    void stepChanged();

    QToolButton* m_play;
    QComboBox* m_speed;
    QSlider* m_scrub;
    QLabel* m_label;
    QTimer* m_timer;
    double m_time = 0;
    bool m_settingStep = false;
};

}  // namespace unbolt::views
