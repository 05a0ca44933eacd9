// The Diagnostics panel: what keeps the plan from reaching its targets and what the import
// and preprocessing found wrong: stuck targets with their blockers, the smallest interlocking
// group (with "Fuse these"), overlapping part pairs, thin or un-eroded parts, parts dropped
// at import, the planner's notes (in full, wrapped; inseparable pairs one by one). Every entry
// that names parts has "Select".
#pragma once

#include "unbolt/model/planner_note.h"
#include "unbolt/model/project.h"

#include <QWidget>

class QLabel;
class QStackedWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace unbolt::views {

class PartSelection;

class DiagnosticsPanel : public QWidget {
    Q_OBJECT
public:
    DiagnosticsPanel(model::Project* project, PartSelection* selection, QWidget* parent = nullptr);

    QTreeWidget* treeWidget() const { return m_tree; }
    // The planner's reason when the constraints do not fit (shown first), or empty.
    void setPlanError(const QString& error);

protected:
    // QEvent::LanguageChange: headers, placeholders and buttons anew.
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void rebuild();
    QTreeWidgetItem* addSection(const QString& title, int count);
    QTreeWidgetItem* addEntry(QTreeWidgetItem* section, const QString& what, const QString& details,
                              const std::vector<std::uint32_t>& parts, bool fuseButton = false);
    QString names(const std::vector<std::uint32_t>& parts) const;
    static QString noteTitle(model::NoteKind kind);
    void addNote(QTreeWidgetItem* section, const model::PlannerNote& note);

    model::Project* m_project;
    PartSelection* m_selection;
    QStackedWidget* m_stack;
    QLabel* m_placeholder;
    QTreeWidget* m_tree;
    QString m_planError;
};

}  // namespace unbolt::views
