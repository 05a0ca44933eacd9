// The on-screen 3D viewport (see viewport_widget.h).
#include "unbolt/views/viewport_widget.h"

#include "unbolt/views/part_selection.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QRubberBand>
#include <QSignalBlocker>

namespace unbolt::views {
namespace {

// The tools' overlays, painted by a transparent raster widget over the GL one (the widget
// stack composes them), so they need no GL state of their own and show in grabs too.
class OverlayLayer : public QWidget {
public:
    OverlayLayer(AssemblyView* view, QWidget* parent) : QWidget(parent), m_view(view)
    {
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setAttribute(Qt::WA_NoSystemBackground);
        setFocusPolicy(Qt::NoFocus);
    }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter painter(this);
        m_view->paintOverlays(painter);
    }

private:
    AssemblyView* m_view;
};

}  // namespace

ViewportWidget::ViewportWidget(model::Project* project, PartSelection* selection, QWidget* parent)
    : QOpenGLWidget(parent), m_selection(selection), m_view(new AssemblyView(project, selection, this))
{
    setFormat(viewSurfaceFormat());
    setMouseTracking(true);  // hover needs moves without a button
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(160, 120);
    m_view->setSurface(this);
    connect(m_view, &AssemblyView::repaintNeeded, this, qOverload<>(&QWidget::update));
    connect(m_view, &AssemblyView::contextMenuRequested, this, &ViewportWidget::contextMenuRequested);
    m_overlayLayer = new OverlayLayer(m_view, this);
    m_overlayLayer->setGeometry(rect());
    connect(m_view, &AssemblyView::repaintNeeded, m_overlayLayer, qOverload<>(&QWidget::update));
}

void ViewportWidget::contextMenuEvent(QContextMenuEvent* event)
{
    // A right click is the view's (it opens the menu on release, as a right drag pans); the
    // menu key opens it over the middle of the view, for the selection as it is.
    if (event->reason() == QContextMenuEvent::Keyboard)
        emit contextMenuRequested(rect().center(), -1);
}

ViewportWidget::~ViewportWidget()
{
    releaseGL();
}

void ViewportWidget::initializeGL()
{
    // The context goes away with the window (e.g. re-docking): free its objects first.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewportWidget::releaseGL, Qt::UniqueConnection);
    const QSurfaceFormat actual = context()->format();
    if (actual.majorVersion() * 10 + actual.minorVersion() < 33) {
        m_glError = tr("The 3D view needs OpenGL 3.3; this system offers %1.%2.")
                        .arg(actual.majorVersion())
                        .arg(actual.minorVersion());
        return;
    }
    QString error;
    if (!m_view->initializeGL(&error))
        m_glError = tr("The 3D view could not start its shaders: %1").arg(error);
}

void ViewportWidget::releaseGL()
{
    if (!context())
        return;
    makeCurrent();
    m_view->releaseGL();
    doneCurrent();
}

void ViewportWidget::paintGL()
{
    if (!m_glError.isEmpty()) {
        QPainter painter(this);
        painter.fillRect(rect(), palette().window());
        painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, m_glError);
        return;
    }
    m_view->resize(size(), devicePixelRatioF());
    m_view->paintGL(defaultFramebufferObject());
}

void ViewportWidget::resizeGL(int, int)
{
    m_view->resize(size(), devicePixelRatioF());
    m_overlayLayer->setGeometry(rect());
}

unsigned ViewportWidget::makeContextCurrent()
{
    makeCurrent();
    return defaultFramebufferObject();
}

void ViewportWidget::doneContextCurrent()
{
    doneCurrent();
}

void ViewportWidget::mousePressEvent(QMouseEvent* event)
{
    m_view->mousePress(event);
    updateRubberBand();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event)
{
    m_view->mouseMove(event);
    updateRubberBand();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event)
{
    m_view->mouseRelease(event);
    updateRubberBand();
}

void ViewportWidget::wheelEvent(QWheelEvent* event)
{
    m_view->wheel(event);
}

void ViewportWidget::leaveEvent(QEvent* event)
{
    m_view->pointerLeft();
    QOpenGLWidget::leaveEvent(event);
}

void ViewportWidget::updateRubberBand()
{
    const std::optional<QRect> band = m_view->rubberBand();
    if (!band) {
        if (m_rubberBand)
            m_rubberBand->hide();
        return;
    }
    if (!m_rubberBand)
        m_rubberBand = new QRubberBand(QRubberBand::Rectangle, this);
    m_rubberBand->setGeometry(*band);
    m_rubberBand->show();
}

void ViewportWidget::isolateSelection()
{
    if (m_selection)
        m_view->isolate(m_selection->selected());
}

void ViewportWidget::hideSelection()
{
    if (!m_selection)
        return;
    m_view->hide(m_selection->selected());
    m_selection->clear();  // a hidden selection would be acted on unseen
}

void ViewportWidget::fadeSelection()
{
    if (m_selection)
        m_view->fade(m_selection->selected());
}

void ViewportWidget::setBoxSelectMode(bool on)
{
    m_view->setTool(on ? AssemblyView::Tool::BoxSelect : AssemblyView::Tool::Navigate);
}

QList<QAction*> ViewportWidget::createViewActions(QObject* parent)
{
    QList<QAction*> actions;
    // The texts stay untranslated here: retranslateActions() translates them now and on each
    // language change.
    const auto add = [&](const char* text, QList<QKeySequence> shortcuts, auto slot) {
        auto* action = new QAction(parent);
        m_actionTexts.emplace_back(action, text);
        action->setShortcuts(shortcuts);
        connect(action, &QAction::triggered, this, slot);
        actions.append(action);
        return action;
    };
    // A digit and the same digit on the keypad (which X11 reports with KeypadModifier).
    const auto digit = [](Qt::Key key, Qt::KeyboardModifiers modifiers = {}) {
        return QList<QKeySequence>{QKeySequence(modifiers | key), QKeySequence(modifiers | Qt::KeypadModifier | key)};
    };
    add(QT_TR_NOOP("&Fit All"), {QKeySequence(Qt::Key_F)}, [this] { fitAll(); })->setProperty("toolbar", true);
    add(QT_TR_NOOP("Fit &Selection"), {QKeySequence(Qt::ShiftModifier | Qt::Key_F)}, [this] {
        fitSelection();
    })->setProperty("toolbar", true);
    const struct {
        const char* text;
        QList<QKeySequence> shortcuts;
        StandardView view;
    } views[] = {
        {QT_TR_NOOP("Fro&nt View"), digit(Qt::Key_1), StandardView::Front},
        {QT_TR_NOOP("&Back View"), digit(Qt::Key_1, Qt::ControlModifier), StandardView::Back},
        {QT_TR_NOOP("&Right View"), digit(Qt::Key_3), StandardView::Right},
        {QT_TR_NOOP("&Left View"), digit(Qt::Key_3, Qt::ControlModifier), StandardView::Left},
        {QT_TR_NOOP("&Top View"), digit(Qt::Key_7), StandardView::Top},
        {QT_TR_NOOP("Botto&m View"), digit(Qt::Key_7, Qt::ControlModifier), StandardView::Bottom},
        {QT_TR_NOOP("&Isometric View"), digit(Qt::Key_0), StandardView::Isometric},
    };
    for (const auto& entry : views) {
        const StandardView view = entry.view;
        add(entry.text, entry.shortcuts, [this, view] {
            setStandardView(view);
        })->setProperty("standardView", int(view));
    }
    QAction* orthographic = add(QT_TR_NOOP("&Orthographic Projection"), digit(Qt::Key_5), [] {});
    orthographic->setCheckable(true);
    orthographic->setProperty("toolbar", true);
    orthographic->setChecked(m_view->camera().projection() == Projection::Orthographic);
    connect(orthographic, &QAction::toggled, this,
            [this](bool on) { setProjection(on ? Projection::Orthographic : Projection::Perspective); });
    // The projection may also change through the slots: keep the check mark in step.
    connect(m_view, &AssemblyView::repaintNeeded, orthographic, [this, orthographic] {
        const QSignalBlocker blocker(orthographic);
        orthographic->setChecked(m_view->camera().projection() == Projection::Orthographic);
    });
    add(QT_TR_NOOP("&Hide Selected Parts"), {QKeySequence(Qt::Key_H)}, [this] { hideSelection(); });
    add(QT_TR_NOOP("Isolat&e Selected Parts"), {QKeySequence(Qt::Key_I)}, [this] { isolateSelection(); });
    add(QT_TR_NOOP("F&ade Selected Parts"), {}, [this] { fadeSelection(); });
    add(QT_TR_NOOP("Sho&w All Parts"), {QKeySequence(Qt::AltModifier | Qt::Key_H)}, [this] { showAll(); });
    QAction* box = add(QT_TR_NOOP("Bo&x Selection"), {QKeySequence(Qt::Key_B)}, [] {});
    box->setCheckable(true);
    box->setProperty("toolbar", true);
    connect(box, &QAction::toggled, this, &ViewportWidget::setBoxSelectMode);
    retranslateActions();
    return actions;
}

void ViewportWidget::retranslateActions()
{
    for (const auto& [action, text] : m_actionTexts)
        if (action)
            action->setText(tr(text));
}

void ViewportWidget::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateActions();
    QOpenGLWidget::changeEvent(event);
}

}  // namespace unbolt::views
