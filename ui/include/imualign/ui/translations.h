#pragma once
// The GUI's translations: every user-visible text of ui/ goes through tr(),
// so a translation is a compiled Qt .qm file, no code change. Loaded, in
// order of precedence, from $IMUALIGN_TRANSLATIONS, the directory
// ../share/imualign/translations beside the executable, and the ui
// library's resources (:/imualign/translations); Qt's own texts (dialog
// buttons) from Qt's translations directory. A missing translation is not
// an error: the texts stay in English.

#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace imualign::ui {

// Installs the translators for `locale` on the application; returns the
// files loaded (empty when the texts stay English).
QStringList installTranslations(QCoreApplication &app, const QLocale &locale);

// Where installTranslations() looks for imualign-gui_<locale>.qm, in order.
QStringList translationDirectories();

}  // namespace imualign::ui
