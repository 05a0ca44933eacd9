// The Constraints panel: every constraint the user added (ConstraintListModel) with what it
// applies to; the check box switches one on or off, Delete removes it, and selecting one
// highlights its parts (PartSelection::highlight), as the paper's study participants asked.
#pragma once

#include "unbolt/model/project.h"

#include <QWidget>

class QLabel;
class QListView;
class QStackedWidget;
class QToolButton;

namespace unbolt::model {
class ConstraintListModel;
}

namespace unbolt::views {

class PartSelection;

class ConstraintsPanel : public QWidget {
    Q_OBJECT
public:
    ConstraintsPanel(model::Project* project, PartSelection* selection, QWidget* parent = nullptr);

    QListView* listView() const { return m_list; }
    model::ConstraintListModel* constraintsModel() const { return m_model; }
    // Removes the selected constraints (one undo step); false when none was selected.
    bool deleteSelected();

protected:
    // QEvent::LanguageChange: headers, placeholders and buttons anew.
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    QLabel* m_placeholder = nullptr;
    QLabel* m_hint = nullptr;
    void selectionChanged();
    void updatePlaceholder();

    PartSelection* m_selection;
    model::ConstraintListModel* m_model;
    QStackedWidget* m_stack;
    QListView* m_list;
    QToolButton* m_delete;
};

}  // namespace unbolt::views
