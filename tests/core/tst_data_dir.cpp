// core/data_dir.h: the data files are found beside the running executable
// (<bin>/../share/imualign, staged in the build tree by packaging/), a file
// on disk before the compiled-in copy, the compiled-in copy when the file is
// not on disk. The installed layout is checked by tests/package.
#include "imualign/core/data_dir.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTest>

class TstDataDir : public QObject {
    Q_OBJECT

    static QByteArray contents(const QString &path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

private slots:
    void buildTree_isShareImualignBesideBin()
    {
        const QString expected = QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../share/imualign"));
        QCOMPARE(QString::fromStdString(imualign::dataDirectory()), expected);
        QVERIFY(QFileInfo(expected).isDir());
    }

    void fileOnDisk_winsOverCompiledInCopy()
    {
        // This test compiles its own stand-in for profiles/short.json under :/imualign.
        QVERIFY(QFileInfo::exists(QStringLiteral(":/imualign/profiles/short.json")));
        const QString found = QString::fromStdString(imualign::dataFile("profiles/short.json"));
        QCOMPARE(found, QString::fromStdString(imualign::dataDirectory()) + QStringLiteral("/profiles/short.json"));
        // The staged copy is the source tree's file as it is now.
        QCOMPARE(contents(found), contents(QStringLiteral(IMUALIGN_PROFILE_DIR "/short.json")));
    }

    void fileNotOnDisk_isTheCompiledInCopy()
    {
        const QString found = QString::fromStdString(imualign::dataFile("tests/builtin-only.txt"));
        QCOMPARE(found, QStringLiteral(":/imualign/tests/builtin-only.txt"));
        QCOMPARE(contents(found), QByteArray("compiled into tst_data_dir only\n"));
    }

    void fileNowhere_isEmpty()
    {
        QCOMPARE(imualign::dataFile("profiles/no-such-profile.json"), std::string());
        QCOMPARE(imualign::dataFile(""), std::string());
    }
};

QTEST_GUILESS_MAIN(TstDataDir)
#include "tst_data_dir.moc"
