// The icons of the tools and actions (see tool_icons.h).
#include "unbolt/views/tool_icons.h"

#include "unbolt/model/step_tools.h"

#include <QPainter>
#include <QSvgRenderer>

namespace unbolt::views {

QPixmap toolIcon(model::StepTool tool, int size)
{
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QSvgRenderer renderer(QStringLiteral(":/unbolt/tools/%1.svg").arg(model::stepToolId(tool)));
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    renderer.render(&painter, QRectF(0, 0, size, size));
    return pixmap;
}

int paintToolUses(QPainter& painter, const QRect& rect, const std::vector<model::ToolUse>& uses)
{
    const int icon = std::min(rect.height(), 2 * painter.fontMetrics().height());
    const qreal ratio = painter.device() ? painter.device()->devicePixelRatioF() : 1.0;
    int x = rect.left();
    for (const model::ToolUse& use : uses) {
        const int textWidth = use.size.isEmpty() ? 0 : painter.fontMetrics().horizontalAdvance(use.size) + 2;
        if (x + icon + textWidth > rect.right() + 1)
            break;
        QPixmap pixmap = toolIcon(use.tool, int(icon * ratio));
        pixmap.setDevicePixelRatio(ratio);
        painter.drawPixmap(QPoint(x, rect.top() + (rect.height() - icon) / 2), pixmap);
        x += icon;
        if (textWidth > 0) {
            painter.drawText(QRect(x + 1, rect.top(), textWidth, rect.height()), Qt::AlignLeft | Qt::AlignVCenter,
                             use.size);
            x += textWidth;
        }
        x += 4;
    }
    return x - rect.left();
}

}  // namespace unbolt::views
