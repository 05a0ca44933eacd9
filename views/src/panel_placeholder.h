// The grey, centred, wrapping text a panel shows in place of its content while it has none
// ("No constraints yet.", "No sequence yet: …").
#pragma once

#include <QLabel>

namespace unbolt::views {

inline QLabel* newPanelPlaceholder(QWidget* parent)
{
    auto* label = new QLabel(parent);
    label->setAlignment(Qt::AlignCenter);
    label->setWordWrap(true);
    label->setEnabled(false);
    return label;
}

}  // namespace unbolt::views
