// The thumbnail timeline (see timeline_panel.h).
#include "unbolt/views/timeline_panel.h"

#include "panel_placeholder.h"
#include "unbolt/model/project.h"
#include "unbolt/views/sequence_picture.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace unbolt::views {
namespace {

// Thumbnails show the region of change with this much around it, and never less than this
// fraction of the model, so a small part keeps some context.
constexpr double kContextScale = 1.8;
constexpr double kMinimumFraction = 0.3;

gpu::BoundingBox thumbnailFrame(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                std::size_t index)
{
    const gpu::BoundingBox region = regionOfChange(presentation, index, 1);
    if (region.isEmpty())
        return model::worldBoundingBox(assembly);
    const Eigen::Vector3d centre = 0.5 * (region.min + region.max);
    const double minimum = kMinimumFraction * model::worldBoundingBox(assembly).diagonal();
    const Eigen::Vector3d half =
        (0.5 * kContextScale * (region.max - region.min)).cwiseMax(Eigen::Vector3d::Constant(0.5 * minimum));
    return {centre - half, centre + half};
}

}  // namespace

TimelinePanel::TimelinePanel(CurrentStep* current, QWidget* parent) : QWidget(parent), m_current(current)
{
    m_orderLabel = new QLabel(this);
    m_order = new QComboBox(this);
    m_order->setObjectName(QStringLiteral("presentationOrder"));
    m_order->addItem(QString(), int(model::PresentationOrder::Disassembly));
    m_order->addItem(QString(), int(model::PresentationOrder::Assembly));
    m_orderLabel->setBuddy(m_order);
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("timelineList"));
    m_list->setViewMode(QListView::IconMode);
    m_list->setFlow(QListView::LeftToRight);
    m_list->setWrapping(false);
    m_list->setMovement(QListView::Static);
    m_list->setResizeMode(QListView::Adjust);
    m_list->setUniformItemSizes(true);
    m_list->setSelectionMode(QAbstractItemView::SingleSelection);
    m_list->setIconSize(kThumbnailSize);
    m_list->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
    m_list->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_list->setSpacing(3);
    m_list->setFixedHeight(kThumbnailSize.height() + m_list->fontMetrics().height() + 34);
    m_placeholder = newPanelPlaceholder(this);
    m_stack = new QStackedWidget(this);
    m_stack->addWidget(m_placeholder);
    m_stack->addWidget(m_list);
    m_stack->setFixedHeight(m_list->height());

    auto* side = new QVBoxLayout;
    side->addWidget(m_orderLabel);
    side->addWidget(m_order);
    side->addStretch();
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(side);
    layout->addWidget(m_stack, 1);

    m_background = new QTimer(this);
    m_background->setInterval(0);
    connect(m_background, &QTimer::timeout, this, &TimelinePanel::renderNext);
    connect(m_order, &QComboBox::currentIndexChanged, this,
            [this] { m_current->setOrder(model::PresentationOrder(m_order->currentData().toInt())); });
    connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!m_following && row >= 0)
            m_current->setIndex(std::size_t(row));
    });
    connect(current->project(), &model::Project::changed, this, [this](const model::ProjectChange& change) {
        if (change.what &
            (model::ModelChanged | model::SequenceChanged | model::PartColoursChanged | model::PartVisibilityChanged)) {
            m_cache.clear();  // the thumbnails show what was
            presentationChanged();
        }
    });
    connect(current, &CurrentStep::presentationChanged, this, &TimelinePanel::presentationChanged);
    connect(current, &CurrentStep::indexChanged, this, &TimelinePanel::indexChanged);
    retranslateUi();
    presentationChanged();
}

TimelinePanel::~TimelinePanel() = default;

std::size_t TimelinePanel::thumbnailCount() const
{
    std::size_t count = 0;
    for (std::size_t i = 0; i < m_current->stepCount(); ++i)
        count += m_cache.count({m_current->order(), i});
    return count;
}

QImage TimelinePanel::thumbnail(std::size_t index) const
{
    const auto found = m_cache.find({m_current->order(), index});
    return found == m_cache.end() ? QImage() : found->second;
}

void TimelinePanel::presentationChanged()
{
    const QSignalBlocker blocker(m_order);
    m_order->setCurrentIndex(m_order->findData(int(m_current->order())));
    m_following = true;
    m_list->clear();
    const model::StepPresentation& presentation = m_current->presentation();
    QPixmap blank(kThumbnailSize);
    blank.fill(palette().color(QPalette::Base));
    for (std::size_t i = 0; i < presentation.size(); ++i) {
        auto* item = new QListWidgetItem(QString::number(i + 1), m_list);
        const QImage cached = thumbnail(i);
        item->setIcon(cached.isNull() ? QIcon(blank) : QIcon(QPixmap::fromImage(cached)));
        item->setTextAlignment(Qt::AlignHCenter);
    }
    m_following = false;
    const model::ProjectData& projectData = m_current->project()->data();
    m_placeholder->setText(projectData.sequence ? tr("The sequence has no steps.") : tr("No sequence yet."));
    m_stack->setCurrentIndex(presentation.empty() ? 0 : 1);
    retranslateUi();  // the tooltips
    indexChanged();
    if (!isComplete())
        m_background->start();
}

void TimelinePanel::indexChanged()
{
    m_following = true;
    const std::optional<std::size_t> index = m_current->index();
    m_list->setCurrentRow(index ? int(*index) : -1);
    if (index && m_list->currentItem())
        m_list->scrollToItem(m_list->currentItem(), QAbstractItemView::PositionAtCenter);
    m_following = false;
}

void TimelinePanel::renderThumbnail(std::size_t index)
{
    if (!m_renderer)
        m_renderer = std::make_unique<SequenceRenderer>(m_current->project());
    const model::Assembly& assembly = m_current->project()->assembly();
    const model::StepPresentation& presentation = m_current->presentation();
    m_renderer->view().resize(kThumbnailSize);
    m_renderer->frame(thumbnailFrame(assembly, presentation, index));
    const QImage image = m_renderer->render(thumbnailPicture(assembly, presentation, index), kThumbnailSize);
    m_cache[{presentation.order(), index}] = image;
    if (QListWidgetItem* item = m_list->item(int(index)))
        item->setIcon(QIcon(QPixmap::fromImage(image)));
}

void TimelinePanel::renderNext()
{
    // The first missing thumbnail, nearest the current step first so what is seen fills first.
    const std::size_t n = m_current->stepCount();
    const std::size_t from = m_current->index().value_or(0);
    for (std::size_t d = 0; d < n; ++d)
        for (const std::size_t i : {from + d, from - d}) {
            if (i >= n || m_cache.count({m_current->order(), i}))
                continue;
            renderThumbnail(i);
            return;  // one per pass: the GUI stays responsive
        }
    m_background->stop();
    emit thumbnailsComplete();
}

void TimelinePanel::renderAll()
{
    for (std::size_t i = 0; i < m_current->stepCount(); ++i)
        if (!m_cache.count({m_current->order(), i}))
            renderThumbnail(i);
    if (m_background->isActive()) {
        m_background->stop();
        emit thumbnailsComplete();
    }
}

void TimelinePanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void TimelinePanel::retranslateUi()
{
    m_orderLabel->setText(tr("&Show as:"));
    m_order->setItemText(0, tr("Disassembly"));
    m_order->setItemText(1, tr("Assembly"));
    m_order->setToolTip(tr("Assembly reverses the order of the steps and the direction of every motion"));
    const model::StepPresentation& presentation = m_current->presentation();
    const model::Assembly& assembly = m_current->project()->assembly();
    for (int row = 0; row < m_list->count() && std::size_t(row) < presentation.size(); ++row) {
        QStringList names;
        for (std::uint32_t p : presentation.step(std::size_t(row)).parts)
            if (p < assembly.parts.size())
                names << assembly.parts[p].name;
        m_list->item(row)->setToolTip(tr("Step %1: %2").arg(row + 1).arg(names.join(QStringLiteral(", "))));
    }
}

}  // namespace unbolt::views
