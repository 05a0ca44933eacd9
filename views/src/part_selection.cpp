// The editor's shared selection (see part_selection.h).
#include "unbolt/views/part_selection.h"

#include <algorithm>

namespace unbolt::views {
namespace {

std::vector<std::uint32_t> sortedUnique(std::vector<std::uint32_t> parts)
{
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    return parts;
}

}  // namespace

bool PartSelection::isSelected(std::uint32_t part) const
{
    return std::binary_search(m_selected.begin(), m_selected.end(), part);
}

void PartSelection::select(std::vector<std::uint32_t> parts)
{
    parts = sortedUnique(std::move(parts));
    if (parts == m_selected)
        return;
    m_selected = std::move(parts);
    emit selectionChanged();
}

void PartSelection::toggle(std::uint32_t part)
{
    std::vector<std::uint32_t> parts = m_selected;
    const auto at = std::lower_bound(parts.begin(), parts.end(), part);
    if (at != parts.end() && *at == part)
        parts.erase(at);
    else
        parts.insert(at, part);
    select(std::move(parts));
}

void PartSelection::setHovered(std::optional<std::uint32_t> part)
{
    if (part == m_hovered)
        return;
    m_hovered = part;
    emit hoveredChanged();
}

void PartSelection::highlight(std::vector<std::uint32_t> parts)
{
    parts = sortedUnique(std::move(parts));
    if (parts == m_highlighted)
        return;
    m_highlighted = std::move(parts);
    emit highlightChanged();
}

}  // namespace unbolt::views
