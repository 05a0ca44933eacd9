// The 3D viewport of the editor: a thin QOpenGLWidget around an AssemblyView (which holds the
// camera, the tools, the hide/fade state and the picking). It follows the project (a replaced
// model rebuilds the GPU buffers and fits the view; colour and visibility edits update the
// instances) and the shared PartSelection (hover, selection, highlight).
//
// For the main window: construct it with the project and the selection, put createViewActions()
// in a View menu or toolbar (they carry the standard shortcuts), or call the slots directly.
#pragma once

#include "unbolt/views/assembly_view.h"

#include <QList>
#include <QOpenGLWidget>
#include <QPointer>

#include <utility>
#include <vector>

class QAction;
class QRubberBand;

namespace unbolt::views {

class ViewportWidget : public QOpenGLWidget, private ViewSurface {
    Q_OBJECT
public:
    ViewportWidget(model::Project* project, PartSelection* selection, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    AssemblyView& view() { return *m_view; }

    // Actions with tr() texts and shortcuts, connected to this viewport: F fit all, Shift+F fit
    // selection, 1/Ctrl+1 front/back, 3/Ctrl+3 right/left, 7/Ctrl+7 top/bottom, 0 isometric
    // (also on the keypad), 5 perspective/orthographic, H hide, I isolate, Alt+H show all, B box
    // select. Owned by `parent`. The standard views carry the property "standardView" (their
    // StandardView), the few that belong on a toolbar the property "toolbar".
    QList<QAction*> createViewActions(QObject* parent);

signals:
    // A right click over `pixel` (widget coordinates) and `part` (−1: the background), or the
    // menu key (the middle of the view, −1).
    void contextMenuRequested(QPoint pixel, int part);

public slots:
    void fitAll() { m_view->fitAll(); }
    void fitSelection() { m_view->fitSelection(); }
    void setStandardView(unbolt::views::StandardView view) { m_view->setStandardView(view); }
    void setProjection(unbolt::views::Projection projection) { m_view->setProjection(projection); }
    void toggleProjection() { m_view->toggleProjection(); }
    void isolateSelection();
    void hideSelection();
    void fadeSelection();
    void showAll() { m_view->showAll(); }
    void setBoxSelectMode(bool on);

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int width, int height) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void retranslateActions();
    // The actions createViewActions() made, with their source texts.
    std::vector<std::pair<QPointer<QAction>, const char*>> m_actionTexts;
    unsigned makeContextCurrent() override;
    void doneContextCurrent() override;
    void releaseGL();
    void updateRubberBand();

    PartSelection* m_selection;
    AssemblyView* m_view;
    QRubberBand* m_rubberBand = nullptr;
    QWidget* m_overlayLayer = nullptr;  // the tools' overlays, over the GL surface
    QString m_glError;
};

}  // namespace unbolt::views
