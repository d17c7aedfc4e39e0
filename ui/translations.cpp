#include "imualign/ui/translations.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QTranslator>

namespace imualign::ui {

QStringList translationDirectories()
{
    QStringList dirs;
    const QString env = qEnvironmentVariable("IMUALIGN_TRANSLATIONS");
    if (!env.isEmpty())
        dirs << env;
    dirs << QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("../share/imualign/translations"))
         << QStringLiteral(":/imualign/translations");
    return dirs;
}

QStringList installTranslations(QCoreApplication &app, const QLocale &locale)
{
    QStringList loaded;
    // Parented to the application: they live as long as it does.
    auto *qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        app.installTranslator(qt);
        loaded << qt->filePath();
    } else {
        delete qt;
    }
    for (const QString &dir : translationDirectories()) {
        auto *ours = new QTranslator(&app);
        if (ours->load(locale, QStringLiteral("imualign-gui"), QStringLiteral("_"), dir)) {
            app.installTranslator(ours);
            loaded << ours->filePath();
            break;
        }
        delete ours;
    }
    return loaded;
}

}  // namespace imualign::ui
