// The viewport's step display (see viewport_step_display.h).
#include "unbolt/views/viewport_step_display.h"

#include "unbolt/model/project.h"
#include "unbolt/model/step_view_commands.h"
#include "unbolt/views/assembly_view.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/step_camera.h"

#include <QPainter>

namespace unbolt::views {

ViewportStepDisplay::ViewportStepDisplay(CurrentStep* current, AssemblyView* view, PartSelection* selection,
                                         QObject* parent)
    : ViewportOverlay(parent), m_current(current), m_view(view), m_selection(selection)
{
    view->addOverlay(this);
    connect(current, &CurrentStep::indexChanged, this, &ViewportStepDisplay::stepChanged);
    connect(current, &CurrentStep::presentationChanged, this, [this] {
        if (m_current->index())
            showPicture();  // a re-plan or a new order: the same step, drawn anew
    });
    connect(current->project(), &model::Project::changed, this, &ViewportStepDisplay::projectChanged);
}

void ViewportStepDisplay::stepChanged()
{
    if (!m_current->index()) {
        stopShowing();
        return;
    }
    showPicture();
    showStepCamera();
}

void ViewportStepDisplay::projectChanged(const model::ProjectChange& change)
{
    if (!(change.what & model::StepViewsChanged) || !m_current->index())
        return;
    showPicture();
    const std::optional<model::StepKey> key = m_current->authoredKey();
    if (key && model::stepViewOf(m_current->project()->data(), *key).camera != m_shownCamera)
        showStepCamera();  // saved or reset: go there; a callout edit leaves the camera alone
}

void ViewportStepDisplay::showStepCamera()
{
    const std::optional<std::size_t> index = m_current->index();
    const std::optional<model::StepKey> key = m_current->authoredKey();
    if (!index || !key)
        return;
    m_shownCamera = model::stepViewOf(m_current->project()->data(), *key).camera;
    showStep(m_view->camera(), m_shownCamera, defaultStepFraming(m_current->presentation(), *index, m_picture.bounds));
    emit changed();
}

void ViewportStepDisplay::showPicture()
{
    const std::optional<std::size_t> index = m_current->index();
    const std::optional<model::StepKey> key = m_current->authoredKey();
    if (!index || !key) {
        stopShowing();
        return;
    }
    const model::ProjectData& data = m_current->project()->data();
    const model::StepView view = model::stepViewOf(data, *key);
    m_picture =
        stepPicture(data.assembly, m_current->presentation(), *index, model::stepDisplayOf(data, *key), view.callouts);
    std::vector<std::uint32_t> absent;
    std::vector<Eigen::Vector3d> offsets(data.assembly.parts.size(), Eigen::Vector3d::Zero());
    for (std::uint32_t p = 0; p < m_picture.poses.size() && p < offsets.size(); ++p) {
        if (m_picture.poses[p].present)
            offsets[p] = m_picture.poses[p].offset;
        else
            absent.push_back(p);
    }
    m_view->showAll();
    m_view->hide(absent);
    m_view->fade(m_picture.faded);
    m_view->setFadedOpacity(m_picture.fadedOpacity);
    m_view->setPartOffsets(std::move(offsets));
    // The highlight is the editor's too (refusals, recurrences): touched only for a step that
    // highlights, and given back after one.
    if (!m_picture.emphasised.empty() || m_highlighting)
        m_selection->highlight(m_picture.emphasised);
    m_highlighting = !m_picture.emphasised.empty();
    m_showing = true;
    emit changed();
}

void ViewportStepDisplay::stopShowing()
{
    if (!m_showing)
        return;
    m_showing = false;
    m_picture = SequencePicture();
    m_shownCamera.reset();
    m_view->showAll();
    m_view->setPartOffsets({});
    m_view->setFadedOpacity(model::StepDisplay().fadedOpacity);
    if (m_highlighting)
        m_selection->highlight({});
    m_highlighting = false;
    emit changed();
}

void ViewportStepDisplay::paint(QPainter& painter, const Camera& camera) const
{
    if (!m_showing)
        return;
    painter.setRenderHint(QPainter::Antialiasing);
    drawPictureGuides(painter, camera, m_current->project()->assembly(), m_picture);
}

}  // namespace unbolt::views
