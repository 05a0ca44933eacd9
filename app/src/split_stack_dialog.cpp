// The Split Stack dialog (see split_stack_dialog.h).
#include "split_stack_dialog.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/views/part_selection.h"

#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace unbolt::app {

SplitStackDialog::SplitStackDialog(model::Project* project, views::PartSelection* selection, QWidget* parent)
    : QDialog(parent), m_project(project), m_selection(selection)
{
    setObjectName(QStringLiteral("splitStackDialog"));
    m_intro = new QLabel(this);
    m_intro->setWordWrap(true);
    m_useSelection = new QPushButton(this);
    m_useSelection->setObjectName(QStringLiteral("useSelectionButton"));
    connect(m_useSelection, &QPushButton::clicked, this, &SplitStackDialog::useSelection);
    m_separatorLabel = new QLabel(this);
    m_separatorLabel->setWordWrap(true);
    m_name = new QLineEdit(this);
    m_nameLabel = new QLabel(this);
    m_nameLabel->setBuddy(m_name);
    m_preview = new QTreeWidget(this);
    m_preview->setObjectName(QStringLiteral("splitStackPreview"));
    m_preview->setColumnCount(2);
    m_preview->setRootIsDecorated(false);
    connect(m_preview, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (!item || !m_split)
            return;
        const int row = m_preview->indexOfTopLevelItem(item);
        const std::vector<model::Partition> list = partitions();
        if (row >= 0 && std::size_t(row) < list.size())
            m_selection->highlight(list[std::size_t(row)].parts);
    });
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Apply | QDialogButtonBox::Close, this);
    connect(m_buttons->button(QDialogButtonBox::Apply), &QPushButton::clicked, this, [this] {
        if (apply())
            accept();
    });
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(this, &QDialog::finished, this, [this] { m_selection->highlight({}); });

    auto* separators = new QHBoxLayout;
    separators->addWidget(m_separatorLabel, 1);
    separators->addWidget(m_useSelection);
    auto* form = new QFormLayout;
    form->addRow(m_nameLabel, m_name);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_intro);
    layout->addLayout(separators);
    layout->addLayout(form);
    layout->addWidget(m_preview, 1);
    layout->addWidget(m_status);
    layout->addWidget(m_buttons);
    resize(460, 420);
    retranslateUi();
    m_name->setText(tr("Stack"));
    connect(m_name, &QLineEdit::textChanged, this, &SplitStackDialog::showPreview);
    useSelection();
}

void SplitStackDialog::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

void SplitStackDialog::retranslateUi()
{
    setWindowTitle(tr("Split Stack"));
    m_intro->setText(tr("Select the separating parts (floors, plates) in the view or the parts tree; the parts "
                        "between consecutive separators become partitions."));
    m_useSelection->setText(tr("&Use Selection"));
    m_nameLabel->setText(tr("&Name:"));
    m_preview->setHeaderLabels({tr("Partition"), tr("Parts")});
    m_buttons->button(QDialogButtonBox::Apply)->setText(tr("&Apply"));
    showPreview();
}

void SplitStackDialog::useSelection()
{
    m_separators = m_selection->selected();
    m_split.reset();
    m_problem.clear();
    const model::ProjectData& projectData = m_project->data();
    if (!projectData.blocking)
        m_problem = tr("Preprocess the model first: the split needs the parts' contacts.");
    else if (!m_separators.empty()) {
        try {
            m_split = model::splitStack(projectData.assembly, projectData.blocking->contacts, m_separators);
        } catch (const model::SplitStackError& error) {
            m_problem = QString::fromUtf8(error.what());
        }
    }
    showPreview();
}

std::vector<model::Partition> SplitStackDialog::partitions() const
{
    if (!m_split)
        return {};
    std::vector<model::Partition> list = m_split->partitions(m_name->text().trimmed());
    // Sections the project cannot fuse (already a partition, crossing one) are left out.
    std::erase_if(list, [&](const model::Partition& p) { return !m_project->partitionProblem(p.parts).isEmpty(); });
    return list;
}

void SplitStackDialog::showPreview()
{
    m_separatorLabel->setText(tr("Separators: %n part(s)", nullptr, int(m_separators.size())));
    m_preview->clear();
    const std::vector<model::Partition> list = partitions();
    std::vector<std::uint32_t> all;
    for (const model::Partition& p : list) {
        QStringList names;
        for (std::uint32_t part : p.parts)
            names << m_project->assembly().parts[part].name;
        auto* item = new QTreeWidgetItem(m_preview, {p.name, tr("%n part(s)", nullptr, int(p.parts.size()))});
        item->setToolTip(1, names.join(QStringLiteral(", ")));
        all.insert(all.end(), p.parts.begin(), p.parts.end());
    }
    if (!m_problem.isEmpty())
        m_status->setText(m_problem);
    else if (m_separators.empty())
        m_status->setText(tr("No separators selected yet."));
    else if (m_split)
        m_status->setText(tr("%n partition(s) to fuse.", nullptr, int(list.size())) + QLatin1Char(' ') +
                          tr("Parts reaching across a separator stay free: %1.").arg(m_split->unassigned.size()));
    m_buttons->button(QDialogButtonBox::Apply)->setEnabled(!list.empty());
    m_selection->highlight(all);
}

bool SplitStackDialog::apply()
{
    const std::vector<model::Partition> list = partitions();
    if (list.empty())
        return false;
    m_project->undoStack()->push(new model::SplitStackCommand(m_project, list));
    return true;
}

}  // namespace unbolt::app
