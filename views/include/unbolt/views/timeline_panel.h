// The thumbnail timeline along the bottom of the window (paper §4.2, Fig. 10d): one thumbnail per
// step, rendered offscreen in the background (one per pass of the event loop) and cached, each
// framed on the step's region of change with the moved parts tinted; the current step is the
// highlighted one; a click or the wheel navigates. It also holds the switch between the
// disassembly and the assembly presentation.
#pragma once

#include "unbolt/views/current_step.h"

#include <QImage>
#include <QWidget>

#include <map>
#include <memory>
#include <utility>

class QComboBox;
class QLabel;
class QListWidget;
class QStackedWidget;
class QTimer;

namespace unbolt::views {

class SequenceRenderer;

class TimelinePanel : public QWidget {
    Q_OBJECT
public:
    static constexpr QSize kThumbnailSize{136, 102};

    explicit TimelinePanel(CurrentStep* current, QWidget* parent = nullptr);
    ~TimelinePanel() override;

    QListWidget* listWidget() const { return m_list; }
    QComboBox* orderBox() const { return m_order; }
    // Thumbnails rendered for the current presentation so far, and one of them (null if not yet).
    std::size_t thumbnailCount() const;
    QImage thumbnail(std::size_t index) const;
    bool isComplete() const { return thumbnailCount() == m_current->stepCount(); }
    // Renders what is missing now, without waiting for the event loop (for print and tests).
    void renderAll();

signals:
    void thumbnailsComplete();

protected:
    void changeEvent(QEvent* event) override;

private:
    using Key = std::pair<model::PresentationOrder, std::size_t>;

    void presentationChanged();
    void indexChanged();
    void renderNext();
    void renderThumbnail(std::size_t index);
    void retranslateUi();

    CurrentStep* m_current;
    std::unique_ptr<SequenceRenderer> m_renderer;  // made on first use (a GL context)
    std::map<Key, QImage> m_cache;                 // cleared when the sequence changes
    QComboBox* m_order;
    QLabel* m_orderLabel;
    QListWidget* m_list;
    QStackedWidget* m_stack;
    QLabel* m_placeholder;
    QTimer* m_background;
    bool m_following = false;
};

}  // namespace unbolt::views
