// Split Stack (paper §4.3): pick the separating parts in the viewport or the parts tree (the
// dialog stays open beside them), see the partitions the operator would make — each section
// listed, its parts highlighted when chosen — and apply them as one undoable step
// (SplitStackCommand).
#pragma once

#include "unbolt/model/project.h"
#include "unbolt/model/split_stack.h"

#include <QDialog>

#include <optional>

class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace unbolt::views {
class PartSelection;
}

namespace unbolt::app {

class SplitStackDialog : public QDialog {
    Q_OBJECT
public:
    SplitStackDialog(model::Project* project, views::PartSelection* selection, QWidget* parent = nullptr);

    // Takes the current selection as the separators and previews their partitions.
    void useSelection();
    const std::vector<std::uint32_t>& separators() const { return m_separators; }
    // The partitions Apply would fuse (empty while the separators do not split a stack).
    std::vector<model::Partition> partitions() const;
    QTreeWidget* previewList() const { return m_preview; }
    // Fuses the previewed partitions (one undo step); false when there are none.
    bool apply();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void showPreview();

    model::Project* m_project;
    views::PartSelection* m_selection;
    std::vector<std::uint32_t> m_separators;
    std::optional<model::SplitStack> m_split;
    QString m_problem;
    QLabel* m_intro;
    QPushButton* m_useSelection;
    QLabel* m_separatorLabel;
    QLineEdit* m_name;
    QLabel* m_nameLabel;
    QTreeWidget* m_preview;
    QLabel* m_status;
    QDialogButtonBox* m_buttons;
};

}  // namespace unbolt::app
