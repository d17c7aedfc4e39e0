#include "imualign/core/data_dir.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace imualign {

std::string dataDirectory()
{
    // applicationDirPath() needs the application object (it warns otherwise).
    if (!QCoreApplication::instance())
        return {};
    const QString dir = QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../share/imualign"));
    return QFileInfo(dir).isDir() ? dir.toStdString() : std::string();
}

std::string dataFile(std::string_view relative)
{
    const QString rel = QString::fromUtf8(relative.data(), qsizetype(relative.size()));
    if (const std::string dir = dataDirectory(); !dir.empty()) {
        const QString on_disk = QDir(QString::fromStdString(dir)).filePath(rel);
        if (QFileInfo(on_disk).isFile())
            return on_disk.toStdString();
    }
    const QString builtin = QStringLiteral(":/imualign/") + rel;
    return QFileInfo(builtin).isFile() ? builtin.toStdString() : std::string();
}

}  // namespace imualign
