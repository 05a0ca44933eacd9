// What the sequence views (exploded view, fast-forward, action diagram, progressive animation)
// share: a SequenceCanvas over a row of controls, a placeholder while there is no sequence,
// following the CurrentStep and the language.
#pragma once

#include "unbolt/views/current_step.h"
#include "unbolt/views/sequence_canvas.h"

#include <QWidget>

class QHBoxLayout;
class QLabel;
class QStackedWidget;

namespace unbolt::views {

class SequenceViewPanel : public QWidget {
    Q_OBJECT
public:
    SequenceCanvas* canvas() const { return m_canvas; }
    CurrentStep* currentStep() const { return m_current; }
    // Shows the current state again (after the sequence, the step or a control changed).
    virtual void refresh() = 0;

protected:
    SequenceViewPanel(CurrentStep* current, QWidget* parent);
    const model::StepPresentation& presentation() const { return m_current->presentation(); }
    const model::Assembly& assembly() const;
    QHBoxLayout* controls() const { return m_controls; }
    // Replaces the canvas by `page` (a notice) until showCanvas().
    void showPage(QWidget* page);
    void showCanvas();
    // The sequence or the order changed (the canvas is shown again when there is a sequence).
    virtual void presentationChanged() { refresh(); }
    virtual void retranslateUi() = 0;
    void changeEvent(QEvent* event) override;
    QString stepText(std::size_t index) const;  // "Step 3 of 16"

private:
    void updatePlaceholder();

    CurrentStep* m_current;
    SequenceCanvas* m_canvas;
    QHBoxLayout* m_controls;
    QStackedWidget* m_stack;
    QLabel* m_placeholder;
};

}  // namespace unbolt::views
