#include "calibration/AtiCalibrationFile.h"
#include "calibration/ElementCsvReader.h"
#include "calibration/Expected.h"
#include "calibration/LoadingSetReader.h"
#include "calibration/SensorGeometry.h"
#include "core/learning/TuningProfileJson.h"
#include "core/storage/Database.h"

#include <QCryptographicHash>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <functional>
#include <map>
#include <optional>

using sc::calibration::Error;
using sc::calibration::Expected;

namespace {

QString corpusRoot()
{
    return QStringLiteral(SPLINECELL_SOURCE_DIR "/tests/data/bad");
}

QByteArray digest(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

/// Each corpus folder's reader: given a path (a copy of the corpus file), the error it gives,
/// or no error when it (wrongly) accepts the file.
using Reader = std::function<std::optional<Error>(const QString &path)>;

std::map<QString, Reader> readers()
{
    std::map<QString, Reader> r;
    r[QStringLiteral("database")] = [](const QString &path) -> std::optional<Error> {
        auto db = sc::core::storage::Database::open(path);
        if (db)
            return std::nullopt;
        return db.error();
    };
    // Every other reader answers Expected<T>; the error is all the corpus needs.
    const auto errorOf = [](const auto &result) -> std::optional<Error> {
        if (result)
            return std::nullopt;
        return result.error();
    };
    r[QStringLiteral("calibration-csv")] = [errorOf](const QString &path) {
        return errorOf(sc::calibration::ElementCsvReader::readFile(path));
    };
    r[QStringLiteral("ati-cal")] = [errorOf](const QString &path) {
        return errorOf(sc::calibration::AtiCalibrationFile::readFile(path));
    };
    r[QStringLiteral("geometry")] = [errorOf](const QString &path) {
        return errorOf(sc::calibration::SensorGeometry::fromJsonFile(path));
    };
    r[QStringLiteral("loading-set")] = [errorOf](const QString &path) {
        return errorOf(sc::calibration::LoadingSetReader::readFile(path));
    };
    r[QStringLiteral("profile")] = [errorOf](const QString &path) {
        return errorOf(sc::core::learning::TuningProfileJson::read(path));
    };
    return r;
}

} // namespace

/// @brief Every file of tests/data/bad gets a clear error that names it, and nothing is written.
class TestBadInputCorpus : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void everyFolderHasAReader()
    {
        const auto known = readers();
        const QStringList folders = QDir(corpusRoot()).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
        QVERIFY(!folders.isEmpty());
        for (const QString &folder : folders)
            QVERIFY2(known.count(folder) == 1,
                     qPrintable(QStringLiteral("no reader for corpus folder ") + folder));
    }

    void corpus_data()
    {
        QTest::addColumn<QString>("folder");
        QTest::addColumn<QString>("file");
        int rows = 0;
        for (const QString &folder : QDir(corpusRoot()).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
            QDir dir(corpusRoot() + QLatin1Char('/') + folder);
            for (const QString &file : dir.entryList(QDir::Files, QDir::Name)) {
                if (file.endsWith(QLatin1String(".expect")))
                    continue;
                QTest::newRow(qPrintable(folder + QLatin1Char('/') + file)) << folder << file;
                ++rows;
            }
        }
        QVERIFY(rows > 0);
    }

    void corpus()
    {
        QFETCH(QString, folder);
        QFETCH(QString, file);
        const QString original = corpusRoot() + QLatin1Char('/') + folder + QLatin1Char('/') + file;
        QFile expectFile(original + QStringLiteral(".expect"));
        QVERIFY2(expectFile.open(QIODevice::ReadOnly),
                 qPrintable(QStringLiteral("missing ") + expectFile.fileName()));
        const QString expected = QString::fromUtf8(expectFile.readAll()).trimmed();
        QVERIFY(!expected.isEmpty());

        // Work on a copy in a folder of its own, so that "nothing written" covers side files too.
        QTemporaryDir dir;
        const QString copy = dir.filePath(file);
        QVERIFY(QFile::copy(original, copy));
        const QByteArray before = digest(copy);
        const auto error = readers().at(folder)(copy);
        QVERIFY2(error.has_value(), qPrintable(QStringLiteral("accepted a bad file: ") + original));
        const QString message = error->toString();
        QVERIFY2(message.contains(expected), qPrintable(message));
        QVERIFY2(message.contains(file),
                 qPrintable(QStringLiteral("the error does not name the file: ") + message));
        QCOMPARE(digest(copy), before);
    }
};

QTEST_GUILESS_MAIN(TestBadInputCorpus)
#include "tst_badinputcorpus.moc"
