// The editor's shared selection: which parts are selected, which one the pointer is over, and
// which parts a panel asks to highlight (e.g. the parts of the constraint selected in the
// Constraints panel). Every panel and the viewport read and write this one object, so they stay
// in sync; it is not part of the document (selecting is not an undoable edit).
#pragma once

#include <QObject>

#include <cstdint>
#include <optional>
#include <vector>

namespace unbolt::views {

class PartSelection : public QObject {
    Q_OBJECT
public:
    explicit PartSelection(QObject* parent = nullptr) : QObject(parent) {}

    // Part indices into Assembly::parts, sorted and unique.
    const std::vector<std::uint32_t>& selected() const { return m_selected; }
    bool isSelected(std::uint32_t part) const;
    std::optional<std::uint32_t> hovered() const { return m_hovered; }
    const std::vector<std::uint32_t>& highlighted() const { return m_highlighted; }

    void select(std::vector<std::uint32_t> parts);  // replaces the selection
    void toggle(std::uint32_t part);
    void clear() { select({}); }
    void setHovered(std::optional<std::uint32_t> part);
    void highlight(std::vector<std::uint32_t> parts);  // replaces the highlight ({} ends it)

signals:
    void selectionChanged();
    void hoveredChanged();
    void highlightChanged();

private:
    std::vector<std::uint32_t> m_selected;
    std::optional<std::uint32_t> m_hovered;
    std::vector<std::uint32_t> m_highlighted;
};

}  // namespace unbolt::views
