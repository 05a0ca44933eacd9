// The editor's language: the user's choice (QSettings), the translators it installs (the
// editor's own .qm files embedded under :/i18n, and Qt's for its standard dialogs where the
// system has them) and the list the Preferences dialog offers.
#pragma once

#include <QList>
#include <QString>

namespace unbolt::app {

struct LanguageChoice {
    QString code;  // empty: the system's language
    QString name;  // in its own language, so a user who cannot read the current one finds it
};

// System default, English, Deutsch.
QList<LanguageChoice> languageChoices();
// The stored choice; empty for the system default.
QString storedLanguage();
// Stores `code`, installs its translators at once; every widget then gets
// QEvent::LanguageChange and retranslates itself.
void chooseLanguage(const QString& code);
// At start: installs the translators of the stored choice.
void applyStoredLanguage();

}  // namespace unbolt::app
