// Action diagrams (paper §4.2, Fig. 10c): a small group of consecutive steps, the current one
// among them, in one picture: the moved parts offset, dashed guide lines from where they were,
// arrows along each motion segment, the rest of the assembly faded.
#pragma once

#include "unbolt/views/sequence_view_panel.h"

class QLabel;
class QPushButton;
class QSpinBox;

namespace unbolt::views {

class ActionDiagramPanel : public SequenceViewPanel {
    Q_OBJECT
public:
    explicit ActionDiagramPanel(CurrentStep* current, QWidget* parent = nullptr);

    std::size_t groupSize() const;
    void setGroupSize(std::size_t size);
    // The group shown: [first, first + count) holds the current step.
    std::size_t firstStep() const;
    std::size_t stepCount() const;
    void refresh() override;

signals:
    void progressiveAnimationRequested();

protected:
    void presentationChanged() override;
    void retranslateUi() override;

private:
    QSpinBox* m_groupSize;
    QLabel* m_label;
    QLabel* m_groupLabel;
    QPushButton* m_animate;
    std::size_t m_framedFirst = std::size_t(-1);
};

}  // namespace unbolt::views
