// The Steps panel: the current sequence (SequenceStepModel) with step numbers, the parts each
// step moves, its motion, and the author's title and notes, edited in place (each edit an
// undo step). Selecting a step selects its parts. The author arranges the steps here: drag rows
// to reorder, merge, split and group identical steps (step_authoring.h); an edit the blocking
// forbids is refused with the reason below the table and its parts highlighted. The Tools
// column shows each step's tool and action icons, set from the context menu; the Tools button
// says which hand tools are at hand (an unavailable one excludes its steps' motions). The
// context menu also edits and deletes the step's callouts and sets how its pictures show the
// other parts (its own display, or the project's default for every step).
#pragma once

#include "unbolt/model/project.h"

#include <QWidget>

class QAction;
class QLabel;
class QMenu;
class QToolButton;
class QStackedWidget;
class QTableView;

namespace unbolt::model {
class SequenceStepModel;
}

namespace unbolt::views {

class CurrentStep;
class PartSelection;

class StepsPanel : public QWidget {
    Q_OBJECT
public:
    StepsPanel(model::Project* project, PartSelection* selection, QWidget* parent = nullptr);

    QTableView* tableView() const { return m_table; }
    model::SequenceStepModel* stepsModel() const { return m_model; }
    // Follows the sequence views' current step (its row is selected) and sets it when one row
    // is selected.
    void setCurrentStep(CurrentStep* current);
    // Actions of the window (the step's camera), added to the context menu after its own.
    void addContextActions(const QList<QAction*>& actions) { m_contextActions += actions; }

protected:
    // QEvent::LanguageChange: headers, placeholders and buttons anew.
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void stepsSelected();
    void sequenceChanged();
    void currentStepChanged();
    void updateButtons();
    void editRefused(const QString& reason, const std::vector<std::uint32_t>& parts);
    std::vector<std::size_t> selectedRows() const;
    void showContextMenu(const QPoint& position);
    void fillAvailableTools();
    void addCalloutMenu(QMenu& menu, std::size_t row);
    void addDisplayMenu(QMenu& menu, std::size_t row);

    model::Project* m_project;
    PartSelection* m_selection;
    CurrentStep* m_current = nullptr;
    bool m_followingStep = false;
    model::SequenceStepModel* m_model;
    QStackedWidget* m_stack;
    QLabel* m_placeholder;
    QLabel* m_summary;
    QTableView* m_table;
    QToolButton* m_group;
    QToolButton* m_merge;
    QToolButton* m_split;
    QToolButton* m_reset;
    QToolButton* m_tools;
    QLabel* m_refusal;
    QList<QAction*> m_contextActions;
};

}  // namespace unbolt::views
