// Edit ▸ Preferences… (see preferences_dialog.h).
#include "preferences_dialog.h"

#include "language.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace unbolt::app {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent)
{
    setObjectName(QStringLiteral("preferencesDialog"));
    m_language = new QComboBox(this);
    m_language->setObjectName(QStringLiteral("languageChoice"));
    const QString stored = storedLanguage();
    for (const LanguageChoice& choice : languageChoices()) {
        m_language->addItem(choice.name, choice.code);
        if (choice.code == stored)
            m_language->setCurrentIndex(m_language->count() - 1);
    }
    connect(m_language, &QComboBox::currentIndexChanged, this,
            [this](int index) { chooseLanguage(m_language->itemData(index).toString()); });
    m_languageLabel = new QLabel(this);
    m_languageLabel->setBuddy(m_language);
    m_languageNote = new QLabel(this);
    m_languageNote->setEnabled(false);
    m_languageNote->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(m_languageLabel, m_language);
    form->addRow(QString(), m_languageNote);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::accept);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addStretch();
    layout->addWidget(buttons);
    retranslateUi();
}

void PreferencesDialog::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

void PreferencesDialog::retranslateUi()
{
    setWindowTitle(tr("Preferences"));
    m_languageLabel->setText(tr("&Language:"));
    m_languageNote->setText(tr("The editor switches at once; the choice is kept for the next start."));
    // "System default" is the one entry not named in its own language.
    m_language->setItemText(0, languageChoices().front().name);
}

}  // namespace unbolt::app
