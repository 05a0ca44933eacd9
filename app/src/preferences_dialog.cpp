// Edit ▸ Preferences… (see preferences_dialog.h).
#include "preferences_dialog.h"

#include "language.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace unbolt::app {
namespace {

const QString kLDrawLibraryKey = QStringLiteral("import/ldrawLibrary");

}  // namespace

QString storedLDrawLibrary()
{
    return QSettings().value(kLDrawLibraryKey).toString();
}

void storeLDrawLibrary(const QString& folder)
{
    QSettings().setValue(kLDrawLibraryKey, folder);
}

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

    m_ldrawLibrary = new QLineEdit(storedLDrawLibrary(), this);
    m_ldrawLibrary->setObjectName(QStringLiteral("ldrawLibrary"));
    m_ldrawLibrary->setClearButtonEnabled(true);
    connect(m_ldrawLibrary, &QLineEdit::textChanged, this, [](const QString& text) { storeLDrawLibrary(text); });
    m_ldrawBrowse = new QPushButton(this);
    connect(m_ldrawBrowse, &QPushButton::clicked, this, [this] {
        const QString folder = QFileDialog::getExistingDirectory(this, tr("LDraw Library"), m_ldrawLibrary->text());
        if (!folder.isEmpty())
            m_ldrawLibrary->setText(folder);
    });
    m_ldrawLabel = new QLabel(this);
    m_ldrawLabel->setBuddy(m_ldrawLibrary);
    m_ldrawNote = new QLabel(this);
    m_ldrawNote->setEnabled(false);
    m_ldrawNote->setWordWrap(true);
    auto* ldrawRow = new QHBoxLayout;
    ldrawRow->addWidget(m_ldrawLibrary, 1);
    ldrawRow->addWidget(m_ldrawBrowse);

    auto* form = new QFormLayout;
    form->addRow(m_languageLabel, m_language);
    form->addRow(QString(), m_languageNote);
    form->addRow(m_ldrawLabel, ldrawRow);
    form->addRow(QString(), m_ldrawNote);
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
    m_ldrawLabel->setText(tr("LDraw &library:"));
    m_ldrawBrowse->setText(tr("Browse…"));
    m_ldrawNote->setText(tr("The folder with parts/ and p/ where LDraw models find the parts they do not embed."));
    // "System default" is the one entry not named in its own language.
    m_language->setItemText(0, languageChoices().front().name);
}

}  // namespace unbolt::app
