// Reading sample columns: text/CSV (decimal commas, BOM, line ends, chunk
// boundaries), raw float64, .npy, gzip, FIFOs and special files, and
// messages that never echo unsafe input bytes.
#include "imualign/core/allan_io.h"
#include "imualign/core/errors.h"

#include <QTemporaryDir>
#include <QTest>

#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <thread>

#include <QDeadlineTimer>

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace imualign;

namespace {

SampleReadOptions cols(std::vector<int> c)
{
    SampleReadOptions o;
    o.columns = std::move(c);
    return o;
}

// The error message of reading `bytes`, or "no exception".
std::string errorOfPath(const std::string &path)
{
    try {
        readSamples(path, {});
    } catch (const PreconditionError &e) {
        return e.what();
    }
    return "no exception";
}

QString errorOf(const std::string &bytes, const SampleReadOptions &o = {})
{
    try {
        readSampleBytes(bytes, o, "in.txt");
    } catch (const PreconditionError &e) {
        return QString::fromUtf8(e.what());
    }
    return QStringLiteral("no exception");
}

// A message is one line of printable ASCII (no input bytes leak into it).
bool safeMessage(const QString &m)
{
    for (QChar c : m)
        if (c.unicode() < 0x20 || c.unicode() >= 0x7f)
            return false;
    return true;
}

std::string bytesOf(const std::vector<double> &v)
{
    return std::string(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(double));
}

std::string npy(const std::string &descr, const std::string &shape, bool fortran, const std::string &data)
{
    std::string h = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") + ", 'shape': " + shape + ", }";
    while ((10 + h.size() + 1) % 64 != 0)
        h += ' ';
    h += '\n';
    std::string out = "\x93NUMPY\x01";
    out += '\0';
    out += static_cast<char>(h.size() & 0xff);
    out += static_cast<char>(h.size() >> 8);
    return out + h + data;
}

std::string gzip(const std::string &data)
{
    z_stream z{};
    deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
    std::string out(deflateBound(&z, static_cast<uLong>(data.size())) + 64, '\0');
    z.next_in = reinterpret_cast<Bytef *>(const_cast<char *>(data.data()));
    z.avail_in = static_cast<uInt>(data.size());
    z.next_out = reinterpret_cast<Bytef *>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

}  // namespace

class TstAllanIo : public QObject {
    Q_OBJECT
private slots:
    void csvWithHeaderAndComments_readsColumns();
    void whitespaceSeparated_readsColumns();
    void longFile_crossesChunks();
    void smallBuffers_sameValuesAsOneBuffer();
    void numbers_exactlyAsFromChars();
    void badInput_throwsWithLine_data();
    void badInput_throwsWithLine();
    void decimalComma_refusedNamingLine_data();
    void decimalComma_refusedNamingLine();
    void integerCsv_notTakenForDecimalCommas();
    void decimalCommaOption_readsValues();
    void utf8Bom_firstSampleKept();
    void crlf_readAndLoneCrRefused();
    void binaryOrHostileText_describedNotEchoed_data();
    void binaryOrHostileText_describedNotEchoed();
    void float64_readsInterleavedColumns();
    void float64_truncatedOrNanRefused();
    void npy_readsF8F4AndBothOrders();
    void npy_badHeaderRefused_data();
    void npy_badHeaderRefused();
    void gzip_textAndNpyAndTwoMembers();
    void gzip_corruptOrTruncatedRefused();
    void fifo_readWithoutHanging();
    void specialFiles_refused();
    void rowLimit_refused();
    void bigFileOnThreads_sameAsOneThread();
    void bigSingleColumnOnThreads_sameAsOneThread();

private:
    std::string write(const QString &name, const std::string &text)
    {
        const std::string path = dir_.filePath(name).toStdString();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    QTemporaryDir dir_;
};

void TstAllanIo::csvWithHeaderAndComments_readsColumns()
{
    const auto path = write("a.csv", "# gyro capture\ntime,gx,gy,gz\n0,1.5,2,3\n\n# pause\n0.1, -1e-3 ,2.5,3.5\r\n");
    const SampleColumns c = readSampleColumns(path, {2, 4});
    QVERIFY(c.had_header);
    QCOMPARE(c.rows, std::int64_t{2});
    QCOMPARE(c.columns[0], (std::vector<double>{1.5, -1e-3}));
    QCOMPARE(c.columns[1], (std::vector<double>{3, 3.5}));
    QVERIFY(c.columns[0].capacity() > c.columns[0].size());  // spare slot for the phase conversion
}

void TstAllanIo::whitespaceSeparated_readsColumns()
{
    const auto path = write("b.txt", "1 2\n3\t4\n  5   6\n+7E-001 8");  // no final newline; '+' and E exponent
    const SampleColumns c = readSampleColumns(path, {1});
    QCOMPARE(c.columns[0], (std::vector<double>{1, 3, 5, 0.7}));
}

void TstAllanIo::longFile_crossesChunks()
{
    std::string text;
    for (int i = 0; i < 300000; ++i)
        text += std::to_string(i) + ".25\n";  // ~2.6 MB: several 1 MiB buffers
    const SampleColumns c = readSampleColumns(write("c.txt", text), {1});
    QCOMPARE(c.rows, std::int64_t{300000});
    for (int i = 0; i < 300000; i += 997)
        QCOMPARE(c.columns[0][static_cast<std::size_t>(i)], i + 0.25);
}

void TstAllanIo::smallBuffers_sameValuesAsOneBuffer()
{
    std::mt19937_64 rng(5);
    std::string text = "# header comment\nx;y;z\n";
    for (int i = 0; i < 3000; ++i)
        text += std::to_string(int(rng() % 1000) - 500) + "." + std::to_string(rng() % 100000) + ";" +
                std::to_string(i) + (i % 7 ? "; " : " ;\t") + "2.5e-3\r\n";
    SampleReadOptions big = cols({3, 1, 2});
    const SampleColumns a = readSampleBytes(text, big, "a");
    for (std::size_t buffer : {std::size_t{40}, std::size_t{61}, std::size_t{4096}}) {
        SampleReadOptions small = big;
        small.buffer_bytes = buffer;
        const SampleColumns b = readSampleBytes(text, small, "b");
        QCOMPARE(b.rows, a.rows);
        QCOMPARE(b.columns, a.columns);
        QVERIFY(b.had_header);
    }
    QCOMPARE(a.rows, std::int64_t{3000});
    QCOMPARE(a.columns[2][2999], 2999.0);
}

void TstAllanIo::numbers_exactlyAsFromChars()
{
    // The fast path must give std::from_chars' double, bit for bit, for every form.
    std::mt19937_64 rng(11);
    std::string text;
    std::vector<double> want;
    char buf[64];
    for (int i = 0; i < 200000; ++i) {
        double x = std::uniform_real_distribution<double>(-3, 3)(rng) * std::pow(10.0, int(rng() % 13) - 6);
        const int prec = 1 + int(rng() % 19);
        const char *fmt = (i % 3 == 0) ? "%.*f" : (i % 3 == 1) ? "%.*g" : "%.*e";
        std::snprintf(buf, sizeof buf, fmt, prec, x);
        double v = 0;
        std::from_chars(buf, buf + std::strlen(buf), v);
        want.push_back(v);
        text += buf;
        text += '\n';
    }
    const SampleColumns c = readSampleBytes(text, {}, "n");
    QCOMPARE(c.columns[0].size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k)
        if (std::memcmp(&c.columns[0][k], &want[k], sizeof(double)) != 0)
            QFAIL(qPrintable(QStringLiteral("line %1: %2 vs %3").arg(k + 1).arg(c.columns[0][k], 0, 'g', 17).arg(want[k], 0, 'g', 17)));
}

void TstAllanIo::badInput_throwsWithLine_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("empty") << "" << "no data rows";
    QTest::newRow("only comments") << "# nothing\n\n" << "no data rows";
    QTest::newRow("word in data") << "1\n2\nabc\n" << ":3: 'abc' in column 1 is not a number";
    QTest::newRow("nan") << "# c\n1\nnan\n" << ":3: 'nan' in column 1 is not a finite number";
    QTest::newRow("inf") << "1\n-inf\n" << ":2: '-inf' in column 1 is not a finite number";
    QTest::newRow("double sign") << "1\n+-2\n" << ":2: '+-2' in column 1 is not a number";
    QTest::newRow("missing column") << "1,2\n3\n" << ":2: column 2 missing";
    QTest::newRow("empty field") << "1,2\n3,,4\n" << ":2: an empty field in column 2 is not a number";
    QTest::newRow("out of range") << "1\n1e999\n" << ":2: '1e999' in column 1 is not a number";
    QTest::newRow("utf-16") << QString::fromLatin1("\xff\xfe" "1\0\n\0", 6) << "UTF-16 text";
}

void TstAllanIo::badInput_throwsWithLine()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    const std::string bytes = text.toLatin1().toStdString();
    const auto path = write("bad.txt", bytes);
    const std::vector<int> c = expected.contains(QStringLiteral("column 2")) ? std::vector<int>{2} : std::vector<int>{1};
    try {
        readSampleColumns(path, c);
        QFAIL("no exception");
    } catch (const PreconditionError &e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(expected), e.what());
        QVERIFY2(QString::fromUtf8(e.what()).startsWith(QString::fromStdString(path)), e.what());
    }
}

void TstAllanIo::decimalComma_refusedNamingLine_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("expected");
    // The file: one value per line with decimal commas; read as "0" before the fix.
    QTest::newRow("one column") << "# rate\n0,2003\n0,1987\n-0,0012\n" << 1 << "in.txt:2: one comma between digits";
    QTest::newRow("one column, second field") << "0,2003\n0,1987\n" << 2 << "in.txt:1: one comma between digits";
    QTest::newRow("semicolons") << "gx;gy\n0,5;1,25\n" << 1 << "in.txt:2: a comma between digits while ';'";
    QTest::newRow("tabs") << "0,5\t1,25\n" << 2 << "in.txt:1: a comma between digits while ';'";
    QTest::newRow("blanks") << "1\n0,5 1,25\n" << 1 << "in.txt:2: a comma between digits while ';'";
}

void TstAllanIo::decimalComma_refusedNamingLine()
{
    QFETCH(QString, text);
    QFETCH(int, column);
    QFETCH(QString, expected);
    const QString m = errorOf(text.toStdString(), cols({column}));
    QVERIFY2(m.startsWith(expected), qPrintable(m));
    QVERIFY2(m.contains(QStringLiteral("--decimal-comma")), qPrintable(m));
}

void TstAllanIo::integerCsv_notTakenForDecimalCommas()
{
    // Raw counts, three axes: commas between digits are separators here.
    const SampleColumns c = readSampleBytes("12,-3,7\n0,5,9\n", cols({2}), "n");
    QCOMPARE(c.columns[0], (std::vector<double>{-3, 5}));
    // Floats with commas as separators.
    QCOMPARE(readSampleBytes("0.5,1\n1,2.5\n", cols({2}), "n").columns[0], (std::vector<double>{1, 2.5}));
    // Two integer columns are ambiguous; --decimal-point says the commas separate.
    SampleReadOptions o = cols({2});
    o.decimal = DecimalMark::Point;
    QCOMPARE(readSampleBytes("0,2003\n1,2004\n", o, "n").columns[0], (std::vector<double>{2003, 2004}));
}

void TstAllanIo::decimalCommaOption_readsValues()
{
    SampleReadOptions o = cols({1, 2});
    o.decimal = DecimalMark::Comma;
    const SampleColumns c = readSampleBytes("gx;gy\n0,2003;-1,5\n-0,0012\t2,5e-3\n7;8\n", o, "n");
    QVERIFY(c.had_header);
    QCOMPARE(c.columns[0], (std::vector<double>{0.2003, -0.0012, 7}));
    QCOMPARE(c.columns[1], (std::vector<double>{-1.5, 2.5e-3, 8}));
    o.columns = {1};
    const QString m = errorOf("0,5\n1.5\n", o);  // a point is not a decimal mark then
    QVERIFY2(m.startsWith(QStringLiteral("in.txt:2: '1.5' in column 1 is not a number")), qPrintable(m));
}

void TstAllanIo::utf8Bom_firstSampleKept()
{
    // Before the fix the BOM made the first row a "header" and dropped its sample.
    const SampleColumns c = readSampleColumns(write("bom.txt", "\xEF\xBB\xBF" "0.5\n0.25\n"), {1});
    QVERIFY(!c.had_header);
    QCOMPARE(c.columns[0], (std::vector<double>{0.5, 0.25}));
    // A header after the BOM is still a header (its commas also mark "1,2" as two integer columns).
    const SampleColumns h = readSampleBytes("\xEF\xBB\xBFgx,gy\n1,2\n", cols({2}), "n");
    QVERIFY(h.had_header);
    QCOMPARE(h.columns[0], (std::vector<double>{2}));
}

void TstAllanIo::crlf_readAndLoneCrRefused()
{
    QCOMPARE(readSampleBytes("1\r\n2 \r\n\r\n3\r\n", {}, "n").columns[0], (std::vector<double>{1, 2, 3}));
    const QString m = errorOf("1\r2\r3\r\n");  // old Mac line ends: before, one sample and exit 0
    QVERIFY2(m.startsWith(QStringLiteral("in.txt:1: a carriage return inside the line")), qPrintable(m));
}

void TstAllanIo::binaryOrHostileText_describedNotEchoed_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("expected");
    std::vector<double> v{1.5, 2.5, 3.5};
    QTest::newRow("raw float64 read as text") << QByteArray::fromStdString(bytesOf(v)) << "in.txt: binary data (a NUL byte at offset 0)";
    QTest::newRow("terminal escape") << QByteArray("1\n\x1b[31mred\x1b[0m\n") << "in.txt:2: binary data (a 12-byte field with control bytes) in column 1";
    QTest::newRow("NUL late") << (QByteArray("1\n").repeated(3000) + QByteArray("2\0\n", 3)) << "in.txt:3001: binary data";
    QTest::newRow("non-ASCII") << QByteArray("1\n\xc3\xa9t\xc3\xa9\n") << "in.txt:2: non-ASCII text (a 5-byte field) in column 1";
    QTest::newRow("long field") << QByteArray("1\n" + QByteArray(100, 'x') + "\n") << "in.txt:2: a 100-byte field in column 1";
    QTest::newRow("line beyond the buffer") << QByteArray(2 << 20, '7') << "longer than 1048576 bytes";
}

void TstAllanIo::binaryOrHostileText_describedNotEchoed()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, expected);
    const QString m = errorOf(bytes.toStdString());
    QVERIFY2(m.startsWith(expected) || (expected.startsWith(QLatin1Char('l')) && m.contains(expected)), qPrintable(m));
    QVERIFY2(safeMessage(m), qPrintable(m));
}

void TstAllanIo::float64_readsInterleavedColumns()
{
    SampleReadOptions o = cols({1});
    o.format = SampleFormat::Float64;
    const std::vector<double> v{0.25, -1e-300, 3.0, 4.5, 5.0, 6.0};
    QCOMPARE(readSamples(write("a.f64", bytesOf(v)), o).columns[0], v);
    o.f64_columns = 3;
    o.columns = {3, 1};
    const SampleColumns c = readSampleBytes(bytesOf(v), o, "n");
    QCOMPARE(c.rows, std::int64_t{2});
    QCOMPARE(c.columns[0], (std::vector<double>{3.0, 6.0}));
    QCOMPARE(c.columns[1], (std::vector<double>{0.25, 4.5}));
}

void TstAllanIo::float64_truncatedOrNanRefused()
{
    SampleReadOptions o;
    o.format = SampleFormat::Float64;
    std::vector<double> v{1, 2, 3};
    QCOMPARE(errorOf(bytesOf(v).substr(0, 20), o), QStringLiteral("in.txt: 4 bytes after the last complete row of 1 float64 values (truncated or not float64?)"));
    v[1] = std::nan("");
    QCOMPARE(errorOf(bytesOf(v), o), QStringLiteral("in.txt: the value at row 2, column 1 is NaN or infinite"));
    o.f64_columns = 2;
    o.columns = {3};
    QVERIFY(errorOf(bytesOf({1, 2}), o).contains(QStringLiteral("column 3 missing (the data has 2 per row)")));
}

void TstAllanIo::npy_readsF8F4AndBothOrders()
{
    const std::vector<double> v{1.5, -2.25, 3.0, 4.0, 5.5, 6.0};
    QCOMPARE(readSampleColumns(write("a.npy", npy("<f8", "(6,)", false, bytesOf(v))), {1}).columns[0], v);
    const std::vector<float> f{1.5f, 2.5f, 3.5f, 4.5f};
    const std::string fb(reinterpret_cast<const char *>(f.data()), f.size() * 4);
    QCOMPARE(readSampleBytes(npy("<f4", "(2, 2)", false, fb), cols({2}), "n").columns[0], (std::vector<double>{2.5, 4.5}));
    // (3, 2) in C order: rows (1.5, -2.25), (3, 4), (5.5, 6); in Fortran order the columns are contiguous.
    QCOMPARE(readSampleBytes(npy("<f8", "(3, 2)", false, bytesOf(v)), cols({2}), "n").columns[0], (std::vector<double>{-2.25, 4, 6}));
    QCOMPARE(readSampleBytes(npy("<f8", "(3, 2)", true, bytesOf(v)), cols({2}), "n").columns[0], (std::vector<double>{4, 5.5, 6}));
    QCOMPARE(readSampleBytes(npy("<f8", "(6, 1)", false, bytesOf(v)), cols({1}), "n").rows, std::int64_t{6});
}

void TstAllanIo::npy_badHeaderRefused_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("expected");
    const std::string d = bytesOf({1, 2, 3, 4});
    QTest::newRow("big-endian") << QByteArray::fromStdString(npy(">f8", "(4,)", false, d)) << "in.txt: .npy dtype '>f8' is not supported";
    QTest::newRow("integers") << QByteArray::fromStdString(npy("<i4", "(4,)", false, d)) << "in.txt: .npy dtype '<i4' is not supported";
    QTest::newRow("3-D") << QByteArray::fromStdString(npy("<f8", "(1, 2, 2)", false, d)) << "in.txt: .npy array of 3 dimensions";
    QTest::newRow("truncated data") << QByteArray::fromStdString(npy("<f8", "(5,)", false, d)) << "in.txt: truncated: 5 rows declared, 4 complete";
    QTest::newRow("empty") << QByteArray::fromStdString(npy("<f8", "(0,)", false, "")) << "in.txt: no data (an empty .npy array)";
    QTest::newRow("header cut") << QByteArray::fromStdString(npy("<f8", "(4,)", false, d).substr(0, 30)) << "in.txt: truncated .npy header";
    QTest::newRow("hostile dtype") << QByteArray::fromStdString(npy("\x1b]0;x\x07", "(4,)", false, d)) << "in.txt: .npy dtype binary data";
}

void TstAllanIo::npy_badHeaderRefused()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, expected);
    const QString m = errorOf(bytes.toStdString());
    QVERIFY2(m.startsWith(expected), qPrintable(m));
    QVERIFY2(safeMessage(m), qPrintable(m));
}

void TstAllanIo::gzip_textAndNpyAndTwoMembers()
{
    std::string text;
    for (int i = 0; i < 200000; ++i)
        text += std::to_string(i % 1000) + ".5\n";
    const SampleColumns plain = readSampleBytes(text, {}, "t");
    const SampleColumns z = readSamples(write("t.txt.gz", gzip(text)), {});
    QCOMPARE(z.columns, plain.columns);
    const std::vector<double> v{1.5, 2.5, 3.5};
    QCOMPARE(readSampleBytes(gzip(npy("<f8", "(3,)", false, bytesOf(v))), {}, "n").columns[0], v);
    // Two members (cat a.gz b.gz) read as one stream, as gzip -d does.
    QCOMPARE(readSampleBytes(gzip("1\n2\n") + gzip("3\n"), {}, "n").columns[0], (std::vector<double>{1, 2, 3}));
}

void TstAllanIo::gzip_corruptOrTruncatedRefused()
{
    std::string text;
    for (int i = 0; i < 5000; ++i)
        text += std::to_string(i) + "\n";
    const std::string z = gzip(text);
    QCOMPARE(errorOf(z.substr(0, z.size() / 2)), QStringLiteral("in.txt: truncated gzip data"));
    std::string bad = z;
    bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x55);
    bad[bad.size() / 2 + 1] = static_cast<char>(bad[bad.size() / 2 + 1] ^ 0xaa);
    QVERIFY2(errorOf(bad).startsWith(QStringLiteral("in.txt: corrupt gzip data")), qPrintable(errorOf(bad)));
    QCOMPARE(errorOf(z + "junk"), QStringLiteral("in.txt: data after the end of the gzip stream"));
}

void TstAllanIo::fifo_readWithoutHanging()
{
    const std::string path = dir_.filePath(QStringLiteral("fifo")).toStdString();
    QCOMPARE(::mkfifo(path.c_str(), 0600), 0);
    // No writer: the read ends at once (before, opening a FIFO waited for a writer).
    QVERIFY(QString::fromUtf8(std::string(errorOfPath(path)).c_str()).contains(QStringLiteral("no data rows")));
    // A writer that holds the FIFO open (O_RDWR does not block) with the data queued.
    const int w = ::open(path.c_str(), O_RDWR);
    QVERIFY(w >= 0);
    const std::string data = "1.5\n2.5\n";
    QCOMPARE(::write(w, data.data(), data.size()), static_cast<ssize_t>(data.size()));
    SampleColumns c;
    std::thread reader([&] { c = readSamples(path, {}); });
    // Close the writer once the reader has taken the bytes: then it sees the end.
    int queued = 1;
    for (QDeadlineTimer t(20000); queued > 0 && !t.hasExpired(); std::this_thread::yield())
        QVERIFY(::ioctl(w, FIONREAD, &queued) == 0);
    ::close(w);
    reader.join();
    QCOMPARE(c.columns[0], (std::vector<double>{1.5, 2.5}));
}

void TstAllanIo::specialFiles_refused()
{
    auto err = [](const std::string &p) {
        try {
            readSamples(p, {});
        } catch (const PreconditionError &e) {
            return QString::fromUtf8(e.what());
        }
        return QStringLiteral("no exception");
    };
    QCOMPARE(err("/dev/zero"), QStringLiteral("/dev/zero: a device, not a file or a pipe"));  // before: memory grew without end
    QCOMPARE(err(dir_.path().toStdString()), QString::fromStdString(dir_.path().toStdString() + ": a directory, not a file or a pipe"));
    QVERIFY(err(dir_.filePath(QStringLiteral("missing")).toStdString()).contains(QStringLiteral("cannot open (No such file")));
    QCOMPARE(err("bad\x1b[2Jname\n"), QStringLiteral("bad\\x1b[2Jname\\x0a: cannot open (No such file or directory)"));
}

void TstAllanIo::rowLimit_refused()
{
    SampleReadOptions o;
    o.max_rows = 3;
    QCOMPARE(errorOf("1\n2\n3\n4\n", o), QStringLiteral("in.txt:4: more than 3 rows, the reader's limit"));
    o.format = SampleFormat::Float64;
    QCOMPARE(errorOf(bytesOf({1, 2, 3, 4}), o), QStringLiteral("in.txt: more than 3 rows, the reader's limit"));
}

void TstAllanIo::bigFileOnThreads_sameAsOneThread()
{
    // >= 16 MiB: read in parts on threads; the result must not depend on it.
    std::mt19937_64 rng(3);
    std::string text = "# capture\ngx,gy\n";
    for (int i = 0; text.size() < (std::size_t{20} << 20); ++i) {
        text += std::to_string(double(rng() % 2000000) / 1e6 - 1) + "," + std::to_string(i) + (i % 5 ? "\n" : "\r\n");
        if (i % 100000 == 7)
            text += "# a comment in the middle\n\n";
    }
    const std::string path = write("big.csv", text);
    SampleReadOptions one = cols({2, 1}), two = one;
    two.threads = 2;
    const SampleColumns a = readSamples(path, one), b = readSamples(path, two);
    QVERIFY(a.had_header && b.had_header);
    QCOMPARE(b.rows, a.rows);
    QVERIFY(b.columns == a.columns);
    QCOMPARE(b.columns[0].back(), double(a.rows - 1));
    // A bad line far into the file: the message and line are those of the sequential read.
    text += "0.5,oops\n";
    const std::string bad = write("big-bad.csv", text);
    QString m1, m2;
    try { readSamples(bad, one); } catch (const PreconditionError &e) { m1 = QString::fromUtf8(e.what()); }
    try { readSamples(bad, two); } catch (const PreconditionError &e) { m2 = QString::fromUtf8(e.what()); }
    QVERIFY2(m1.contains(QStringLiteral("'oops' in column 2 is not a number")), qPrintable(m1));
    QCOMPARE(m2, m1);
}

void TstAllanIo::bigSingleColumnOnThreads_sameAsOneThread()
{
    // One column (the parser's fast path into each part's slice), a byte-order
    // mark and a header, comments and blank lines in the middle (gaps the
    // slices must close), and no line end after the last value.
    std::mt19937_64 rng(5);
    std::string text = "\xEF\xBB\xBF# rate\ngz\n";
    for (int i = 0; text.size() < (std::size_t{18} << 20); ++i) {
        text += std::to_string(double(rng() % 2000000) / 1e6 - 1) + "\n";
        if (i % 250000 == 11)
            text += "\n# a comment in the middle\n   \n";
    }
    text += "0.125";
    const std::string path = write("big.txt", text);
    SampleReadOptions one = cols({1}), two = one;
    two.threads = 2;
    const SampleColumns a = readSamples(path, one), b = readSamples(path, two);
    QVERIFY(a.had_header && b.had_header);
    QVERIFY(a.rows > 1500000);
    QCOMPARE(b.rows, a.rows);
    QCOMPARE(b.columns[0].size(), std::size_t(a.rows));
    QVERIFY(b.columns == a.columns);
    QCOMPARE(b.columns[0].back(), 0.125);
    // Decimal commas (one per line, no point anywhere): the same refusal, naming the same line.
    std::string commas;
    while (commas.size() < (std::size_t{17} << 20))
        commas += "0,25\n";
    const std::string cpath = write("commas.txt", commas);
    QString m1, m2;
    try { readSamples(cpath, one); } catch (const PreconditionError &e) { m1 = QString::fromUtf8(e.what()); }
    try { readSamples(cpath, two); } catch (const PreconditionError &e) { m2 = QString::fromUtf8(e.what()); }
    QVERIFY2(m1.contains(QStringLiteral("commas.txt:1: one comma between digits")), qPrintable(m1));
    QCOMPARE(m2, m1);
}

QTEST_APPLESS_MAIN(TstAllanIo)
#include "tst_allan_io.moc"
