// The parts tree (see assembly_tree.h).
#include "unbolt/views/assembly_tree.h"

#include <QHash>
#include <QHeaderView>
#include <QPainter>
#include <QPixmap>

namespace unbolt::views {
namespace {

QIcon colourSwatch(const std::array<float, 4>& colour)
{
    QPixmap pixmap(12, 12);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QColor(60, 60, 60));
    painter.setBrush(QColor::fromRgbF(colour[0], colour[1], colour[2]));
    painter.drawRoundedRect(QRectF(0.5, 0.5, 11, 11), 2, 2);
    return QIcon(pixmap);
}

}  // namespace

AssemblyTree::AssemblyTree(QWidget* parent) : QTreeWidget(parent)
{
    setColumnCount(3);
    setHeaderLabels({tr("Part"), tr("Triangles"), tr("Geometry")});
    header()->setStretchLastSection(false);
    header()->setSectionResizeMode(0, QHeaderView::Stretch);
    header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    setMinimumWidth(280);
    setUniformRowHeights(true);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setAlternatingRowColors(true);
}

void AssemblyTree::showAssembly(const model::Assembly& assembly)
{
    clear();
    QHash<QString, QTreeWidgetItem*> groups;
    auto groupItem = [&](const QString& path) -> QTreeWidgetItem* {
        QTreeWidgetItem* parent = nullptr;
        QString prefix;
        for (const QString& piece : path.split(QLatin1Char('/'), Qt::SkipEmptyParts)) {
            prefix = prefix.isEmpty() ? piece : prefix + QLatin1Char('/') + piece;
            QTreeWidgetItem*& item = groups[prefix];
            if (!item) {
                item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
                item->setText(0, piece);
                item->setExpanded(true);
            }
            parent = item;
        }
        return parent;
    };
    for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
        const model::Part& part = assembly.parts[i];
        const model::Geometry& geometry = assembly.geometries[std::size_t(part.geometry)];
        const int slash = int(part.nodePath.lastIndexOf(QLatin1Char('/')));
        QTreeWidgetItem* parent = slash > 0 ? groupItem(part.nodePath.left(slash)) : nullptr;
        auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
        item->setText(0, part.name);
        item->setIcon(0, colourSwatch(part.colour));
        item->setText(1, QString::number(geometry.mesh.triangles.size()));
        item->setText(2, geometry.name);
        item->setData(0, Qt::UserRole, int(i));
        item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
        if (!geometry.preparation.closed)
            item->setToolTip(0, tr("Open geometry: %1 boundary edges").arg(geometry.preparation.boundaryEdges));
    }
}

}  // namespace unbolt::views
