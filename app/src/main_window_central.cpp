// The main window's central view (see main_window.h): the 3D viewport, with its view actions in
// the View menu and the toolbar.
#include "main_window.h"

#include "unbolt/views/viewport_widget.h"

#include <QMenu>
#include <QToolBar>

namespace unbolt::app {

QWidget* MainWindow::createCentralView()
{
    m_viewport = new views::ViewportWidget(m_project, m_selection, this);
    m_viewport->setObjectName(QStringLiteral("viewport"));
    m_viewport->setMinimumSize(320, 240);
    return m_viewport;
}

void MainWindow::addViewportActions()
{
    connect(m_zoomInAction, &QAction::triggered, this, [this] { m_viewport->view().zoomSteps(1); });
    connect(m_zoomOutAction, &QAction::triggered, this, [this] { m_viewport->view().zoomSteps(-1); });
    m_zoomInAction->setEnabled(true);
    m_zoomOutAction->setEnabled(true);
    QToolBar* toolbar = addToolBar(QString());
    toolbar->setObjectName(QStringLiteral("viewToolBar"));
    QMenu* standardViews = nullptr;
    for (QAction* action : m_viewport->createViewActions(this)) {
        // The standard views go to a submenu, the others to the menu, a few to the toolbar.
        if (action->property("standardView").isValid()) {
            if (!standardViews)
                standardViews = m_viewMenu->addMenu(QString());
            standardViews->addAction(action);
            continue;
        }
        m_viewMenu->addAction(action);
        if (action->property("toolbar").toBool())
            toolbar->addAction(action);
    }
    translated([toolbar, standardViews] {
        toolbar->setWindowTitle(tr("View"));
        if (standardViews)
            standardViews->setTitle(tr("&Standard Views"));
    });
}

}  // namespace unbolt::app
