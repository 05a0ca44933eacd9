// The Statistics panel: the paper's Table 1 columns for the current project, as
// `unbolt-cli stats` computes them (model/project_statistics.h): the model's size, the
// catalog and C-space exhaustion, T_prep, and from the planner T_plan, "Global", "Dual" and
// "Interaction".
#pragma once

#include "unbolt/model/project.h"
#include "unbolt/model/project_statistics.h"

#include <QWidget>

#include <optional>

class QTreeWidget;
class QTreeWidgetItem;

namespace unbolt::views {

class StatisticsPanel : public QWidget {
    Q_OBJECT
public:
    explicit StatisticsPanel(model::Project* project, QWidget* parent = nullptr);

    QTreeWidget* treeWidget() const { return m_tree; }
    // What the background planner measured: the last plan's time and, once computed, the
    // interference columns (cleared with nullopt).
    void setPlanFigures(std::optional<double> planMilliseconds,
                        const std::optional<model::InterferenceStatistics>& interference);
    // The value shown for a quantity, for the tests.
    QString value(const QString& quantity) const;

protected:
    // QEvent::LanguageChange: headers, placeholders and buttons anew.
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void rebuild();
    QTreeWidgetItem* addGroup(const QString& title);
    void addRow(QTreeWidgetItem* group, const QString& quantity, const QString& value, const QString& tip = {});

    model::Project* m_project;
    QTreeWidget* m_tree;
    std::optional<double> m_planMilliseconds;
    std::optional<model::InterferenceStatistics> m_interference;
};

}  // namespace unbolt::views
