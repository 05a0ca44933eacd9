// The one current step the sequence views share (like PartSelection for parts): the timeline,
// the steps panel, the exploded view, fast-forward, action diagrams and the progressive
// animation all read and set it, so they follow each other. It also holds the presentation of
// the project's sequence (model::StepPresentation) in the order the user chose, disassembly or
// assembly, rebuilt when the sequence changes. Not part of the document: moving through the
// steps or switching the order is no edit.
#pragma once

#include "unbolt/model/project_data.h"
#include "unbolt/model/step_presentation.h"

#include <QObject>

#include <cstddef>
#include <optional>

namespace unbolt::model {
class Project;
struct ProjectChange;
}  // namespace unbolt::model

namespace unbolt::views {

class CurrentStep : public QObject {
    Q_OBJECT
public:
    explicit CurrentStep(model::Project* project, QObject* parent = nullptr);

    model::Project* project() const { return m_project; }
    const model::StepPresentation& presentation() const { return m_presentation; }
    std::size_t stepCount() const { return m_presentation.size(); }

    // An index into presentation() (its order), or none (the views then show the first step).
    std::optional<std::size_t> index() const { return m_index; }
    void setIndex(std::optional<std::size_t> index);  // out of range: none
    // The parts of the authored step the current one belongs to: the key of its annotation,
    // tools and view (none without a current step).
    std::optional<model::StepKey> authoredKey() const;
    void next();
    void previous();

    model::PresentationOrder order() const { return m_presentation.order(); }
    // Keeps the same step current, at its place in the new order.
    void setOrder(model::PresentationOrder order);

signals:
    // The sequence or the order changed: every step may differ.
    void presentationChanged();
    void indexChanged();

private:
    void projectChanged(const model::ProjectChange& change);
    void rebuild(model::PresentationOrder order);

    model::Project* m_project;
    model::StepPresentation m_presentation;
    std::optional<std::size_t> m_index;
};

}  // namespace unbolt::views
