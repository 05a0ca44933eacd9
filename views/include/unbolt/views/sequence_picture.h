// One picture of the sequence and the renderer that draws it through the shared OffscreenView,
// so the sequence views, the timeline's thumbnails, print and export draw exactly the same: the
// parts at their poses, the rest of the assembly faded, dashed guide lines from where a moved
// part was to where it is with arrows along each motion segment, for a small moving part a halo
// and a close-up inset, and the author's callouts (a label with a leader line to its part). The
// picture builders below turn a presentation (model::StepPresentation) into what each view shows.
#pragma once

#include "unbolt/model/project_data.h"
#include "unbolt/model/step_presentation.h"
#include "unbolt/views/offscreen_view.h"
#include "unbolt/views/part_selection.h"

#include <QImage>
#include <QPainter>
#include <QSize>

#include <cstdint>
#include <optional>
#include <vector>

namespace unbolt::views {

struct SequencePicture {
    std::vector<model::PartPose> poses;     // one per part; absent parts are not drawn
    std::vector<std::uint32_t> faded;       // drawn see-through: context, not content
    std::vector<std::uint32_t> emphasised;  // tinted: the parts that change
    std::vector<model::PresentationGuide> guides;
    std::vector<std::uint32_t> halos;    // small moving parts: a halo around each
    std::vector<std::uint32_t> closeUp;  // and a close-up inset of these (the rest faded there)
    std::vector<model::Callout> callouts;
    double fadedOpacity = model::StepDisplay().fadedOpacity;
    gpu::BoundingBox bounds;  // of everything drawn, at its pose
};

// The exploded view at `amount` ∈ [0, 1]: every part at its exploded offset.
SequencePicture explodedPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                double amount);
// The assembly over time: `time` ∈ [0, steps] runs through the steps, each along its path.
SequencePicture fastForwardPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                   double time);
// An action diagram of steps [first, first + count): their parts offset, with guides; the rest faded.
SequencePicture actionDiagramPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                     std::size_t first, std::size_t count);
// Step `index` at `t` ∈ [0, 1] of its motion, with its guide; small parts get a close-up.
SequencePicture progressivePicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                   std::size_t index, double t);
// The timeline's thumbnail of step `index`: its parts emphasised at their separated offset; a
// small unit with a halo and the rest faded, so it shows even where other parts would hide it.
SequencePicture thumbnailPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                 std::size_t index);
// The picture of one step as the manual and the viewport's step display show it: its action
// diagram with the step's display (highlight, the parts that stay, the parts already taken out)
// and its callouts.
SequencePicture stepPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                            std::size_t index, const model::StepDisplay& display,
                            const std::vector<model::Callout>& callouts);
// Where steps [first, first + count) change the picture: their units' boxes at rest and
// separated (empty if none).
gpu::BoundingBox regionOfChange(const model::StepPresentation& presentation, std::size_t first, std::size_t count);

// Draws the picture's guides, halos and callouts as seen by `camera` (pixels of its viewport):
// the renderer's pictures and the viewport's step display share it.
void drawPictureGuides(QPainter& painter, const Camera& camera, const model::Assembly& assembly,
                       const SequencePicture& picture, double scale = 1.0);
// Where a callout's leader line starts: the centre of its part's box at the part's pose.
Eigen::Vector3d calloutAnchor(const model::Assembly& assembly, const SequencePicture& picture,
                              const model::Callout& callout);

// Draws pictures with its own offscreen view (GUI thread only, as OffscreenView).
class SequenceRenderer {
public:
    explicit SequenceRenderer(model::Project* project);

    OffscreenView& offscreen() { return m_offscreen; }
    // What a click in the view selects and the pointer hovers (the emphasised parts are its
    // highlight); not the editor's selection.
    PartSelection& selection() { return m_selection; }
    AssemblyView& view() { return m_offscreen.view(); }
    bool isValid() const { return m_offscreen.isValid(); }

    // Puts the picture's parts in the view (poses, hidden and faded parts, emphasis) without
    // drawing: a widget showing the view then picks what the picture shows.
    void stage(const SequencePicture& picture);
    // Frames `bounds` (the picture's when empty) with the view's current orientation.
    void frame(const gpu::BoundingBox& bounds);
    // A step's camera (step_camera.h): `saved`, else the default direction fitted to `framing`.
    void showStep(const std::optional<model::StepCamera>& saved, const gpu::BoundingBox& framing);
    // Stages and draws the picture with its guides, halos and insets at `size`.
    QImage render(const SequencePicture& picture, QSize size);
    // The same without guides and halos (the close-up inset drawn, its rectangle in `inset`), for
    // pages that draw those as vector paths over it with drawGuides().
    QImage renderShaded(const SequencePicture& picture, QSize size, QRect* inset = nullptr);
    // The picture's guides (dashed lines, arrows), halos and callouts in the pixels of the last
    // render, lines `scale` times as wide as on screen.
    void drawGuides(QPainter& painter, const SequencePicture& picture, double scale = 1.0);

private:
    QRect drawInset(QImage& image, const SequencePicture& picture);

    model::Project* m_project;
    PartSelection m_selection;
    OffscreenView m_offscreen;
    gpu::BoundingBox m_framed;
};

}  // namespace unbolt::views
