// The Statistics panel (see statistics_panel.h).
#include "unbolt/views/statistics_panel.h"

#include "unbolt/model/assembly_info.h"

#include <QCoreApplication>
#include <QEvent>
#include <QHeaderView>
#include <QLocale>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace unbolt::views {
namespace {

QString count(std::size_t n)
{
    return QLocale().toString(qulonglong(n));
}

QString seconds(double s)
{
    return s < 1 ? QCoreApplication::translate("unbolt::views::StatisticsPanel", "%1 ms").arg(s * 1e3, 0, 'f', 1)
                 : QCoreApplication::translate("unbolt::views::StatisticsPanel", "%1 s").arg(s, 0, 'f', 2);
}

}  // namespace

StatisticsPanel::StatisticsPanel(model::Project* project, QWidget* parent) : QWidget(parent), m_project(project)
{
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName(QStringLiteral("statisticsTree"));
    m_tree->setColumnCount(2);
    m_tree->setHeaderLabels({tr("Quantity"), tr("Value")});
    m_tree->setRootIsDecorated(false);
    m_tree->setUniformRowHeights(true);
    m_tree->setSelectionMode(QAbstractItemView::NoSelection);
    m_tree->setAlternatingRowColors(true);
    m_tree->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_tree->header()->setStretchLastSection(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_tree);
    connect(project, &model::Project::changed, this, [this](const model::ProjectChange& change) {
        if (change.what &
            (model::ModelChanged | model::BlockingChanged | model::SequenceChanged | model::PartitionsChanged |
             model::ConstraintsChanged | model::TargetsChanged | model::PlanningSettingsChanged))
            rebuild();
    });
    rebuild();
}

void StatisticsPanel::setPlanFigures(std::optional<double> planMilliseconds,
                                     const std::optional<model::InterferenceStatistics>& interference)
{
    m_planMilliseconds = planMilliseconds;
    m_interference = interference;
    rebuild();
}

QTreeWidgetItem* StatisticsPanel::addGroup(const QString& title)
{
    auto* item = new QTreeWidgetItem(m_tree, {title});
    QFont font = item->font(0);
    font.setBold(true);
    item->setFont(0, font);
    item->setFirstColumnSpanned(true);
    item->setExpanded(true);
    return item;
}

void StatisticsPanel::addRow(QTreeWidgetItem* group, const QString& quantity, const QString& value, const QString& tip)
{
    auto* item = new QTreeWidgetItem(group, {quantity, value});
    if (!tip.isEmpty()) {
        item->setToolTip(0, tip);
        item->setToolTip(1, tip);
    }
}

QString StatisticsPanel::value(const QString& quantity) const
{
    for (int g = 0; g < m_tree->topLevelItemCount(); ++g)
        for (int r = 0; r < m_tree->topLevelItem(g)->childCount(); ++r)
            if (m_tree->topLevelItem(g)->child(r)->text(0) == quantity)
                return m_tree->topLevelItem(g)->child(r)->text(1);
    return {};
}

void StatisticsPanel::rebuild()
{
    m_tree->clear();
    const model::ProjectData& d = m_project->data();
    if (d.assembly.parts.empty()) {
        addRow(addGroup(tr("Model")), tr("No model loaded"), tr("import one with File ▸ Import…"));
        return;
    }
    const model::AssemblyInfo info = model::describeAssembly(d.assembly);
    QTreeWidgetItem* m = addGroup(tr("Model"));
    addRow(m, tr("Parts"), count(std::size_t(info.parts)));
    addRow(m, tr("Triangles"), count(info.placedTriangles),
           tr("Placed triangles; %1 unique").arg(count(info.uniqueTriangles)));
    addRow(m, tr("Unique geometries"), count(std::size_t(info.geometries)));
    addRow(m, tr("Closed / open parts"), tr("%1 / %2").arg(info.closedParts).arg(info.openParts));
    addRow(m, tr("Units"), d.assembly.units);

    QTreeWidgetItem* p = addGroup(tr("Preprocessing"));
    if (!d.blocking) {
        addRow(p, tr("Blocking data"), tr("not computed yet (Plan ▸ Preprocess…)"));
    } else {
        const model::BlockingData& b = *d.blocking;
        const gpu::PreprocessStatistics& s = b.statistics;
        addRow(p, tr("Catalog entries"), tr("%1 of %2 pairs").arg(count(s.catalogEntries), count(s.pairs)));
        addRow(p, tr("C-space exhaustion"), tr("%1 %").arg(100 * s.exhaustion, 0, 'f', 3),
               tr("Catalog entries / obstacles needed without reuse"));
        addRow(p, tr("Primitives"),
               tr("%1 kept of %2 (%3× fewer)")
                   .arg(count(s.primitivesKept.total()), count(s.primitivesCandidates.total()))
                   .arg(model::primitiveReduction(s), 0, 'f', 1));
        addRow(p, tr("T_prep"), seconds(s.secondsTotal),
               tr("Preparation %1, catalog %2, contacts %3, sampling %4; %5 backend")
                   .arg(seconds(s.secondsPreparation), seconds(s.secondsCatalog), seconds(s.secondsContacts),
                        seconds(s.secondsSampling), QLatin1String(gpu::backendName(s.backend))));
        addRow(p, tr("Erosion ε / contact δ"),
               tr("%1 / %2 %3").arg(b.epsilon, 0, 'g', 3).arg(b.contactDelta, 0, 'g', 3).arg(d.assembly.units));
        addRow(p, tr("Samples"),
               tr("broad %1, dense r = %2, dual N = %3")
                   .arg(b.broadResolution > 0 ? QStringLiteral("6 × %1 × %1").arg(b.broadResolution) : tr("off"))
                   .arg(b.denseResolution)
                   .arg(b.dualMidpoints > 0 ? QString::number(b.dualMidpoints) : tr("off")));
        addRow(p, tr("Contacts / overlaps"), tr("%1 / %2").arg(b.contacts.contacts.size()).arg(b.overlaps.size()));
        addRow(p, tr("Blocking store"), tr("%1 bytes").arg(count(b.store.byteSize())));
    }

    QTreeWidgetItem* l = addGroup(tr("Planning"));
    addRow(l, tr("Interaction"), count(std::size_t(model::interactionCount(d.planConstraints()))),
           tr("Constraints given to the planner"));
    if (d.sequence) {
        addRow(l, tr("Steps"), count(d.sequence->steps.size()));
        addRow(l, tr("Stuck"), count(d.sequence->stuck.size()));
    }
    addRow(l, tr("T_plan"), m_planMilliseconds ? tr("%1 ms").arg(*m_planMilliseconds, 0, 'f', 2) : tr("—"),
           tr("The last re-plan, in the background, with the plan cache"));
    addRow(l, tr("Global"), m_interference ? count(m_interference->global) : tr("—"),
           tr("Parts locally free but globally blocked at some stage"));
    addRow(l, tr("Dual"), m_interference ? count(m_interference->dual) : tr("—"),
           tr("Parts removed by a dual motion with no straight one free"));
}

void StatisticsPanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void StatisticsPanel::retranslateUi()
{
    m_tree->setHeaderLabels({tr("Quantity"), tr("Value")});
    rebuild();  // every row's text
}

}  // namespace unbolt::views
