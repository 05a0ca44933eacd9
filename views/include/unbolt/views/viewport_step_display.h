// The editor's viewport showing the current step as its page will (issue 15): when a step
// becomes current the viewport goes to the step's camera (the saved one, else framing its
// moving parts) and shows the step's picture (stepPicture: its display, its guides and its
// callouts, the overlay drawing guides and callouts over the parts); when no step is current,
// the model as it is again. The step's camera is taken again only when the step changes or its
// saved camera does, so the user's orbiting in between stays.
#pragma once

#include "unbolt/views/current_step.h"
#include "unbolt/views/sequence_picture.h"
#include "unbolt/views/viewport_overlay.h"

#include <optional>

namespace unbolt::views {

class AssemblyView;
class PartSelection;

class ViewportStepDisplay : public ViewportOverlay {
    Q_OBJECT
public:
    // Adds itself to `view`'s overlays; `current`, `view` and `selection` outlive it.
    ViewportStepDisplay(CurrentStep* current, AssemblyView* view, PartSelection* selection, QObject* parent = nullptr);

    bool isShowing() const { return m_showing; }
    const SequencePicture& picture() const { return m_picture; }
    // The step's camera again: the saved one, else the default.
    void showStepCamera();

    void paint(QPainter& painter, const Camera& camera) const override;

private:
    void stepChanged();
    void projectChanged(const model::ProjectChange& change);
    void showPicture();
    void stopShowing();

    CurrentStep* m_current;
    AssemblyView* m_view;
    PartSelection* m_selection;
    SequencePicture m_picture;
    std::optional<model::StepCamera> m_shownCamera;  // the saved camera last gone to
    bool m_showing = false;
    bool m_highlighting = false;  // the selection's highlight is the step's moving parts
};

}  // namespace unbolt::views
