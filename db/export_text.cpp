#include "imualign/db/export_text.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace imualign::db {

QString csvTextCell(const QString &text)
{
    QString cell = text;
    static const QString kFormulaStarts = QStringLiteral("=+-@\t\r");
    if (!cell.isEmpty() && kFormulaStarts.contains(cell.front()))
        cell.prepend(QLatin1Char('\''));
    const bool quote = cell.contains(QLatin1Char(',')) || cell.contains(QLatin1Char('"')) || cell.contains(QLatin1Char('\n')) ||
                       cell.contains(QLatin1Char('\r')) || cell.startsWith(QLatin1Char(' ')) || cell.endsWith(QLatin1Char(' '));
    if (!quote)
        return cell;
    cell.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + cell + QLatin1Char('"');
}

QString csvRecord(const QStringList &cells) { return cells.join(QLatin1Char(',')) + QLatin1Char('\n'); }

QString cStringLiteral(const QString &text)
{
    QString out = QStringLiteral("\"");
    for (const char ch : text.toUtf8()) {
        const auto b = static_cast<unsigned char>(ch);
        if (b == '"' || b == '\\' || b == '?') {
            out += QLatin1Char('\\');
            out += QLatin1Char(char(b));
        } else if (b >= 0x20 && b < 0x7F) {
            out += QLatin1Char(char(b));
        } else {
            out += QStringLiteral("\\%1").arg(uint(b), 3, 8, QLatin1Char('0'));
        }
    }
    return out + QLatin1Char('"');
}

QString cCommentText(const QString &text)
{
    static const QString kSafe = QStringLiteral(" ._:+-=,()");
    QString out;
    out.reserve(text.size());
    for (const QChar c : text) {
        const ushort u = c.unicode();
        const bool alnum = (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z');
        out += alnum || kSafe.contains(c) ? c : QLatin1Char('_');
    }
    return out;
}

QString cIdentifierPart(const QString &text)
{
    QString id;
    id.reserve(text.size());
    for (const QChar c : text) {
        const ushort u = c.unicode();
        const bool alnum = (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z');
        id += alnum ? c.toUpper() : QLatin1Char('_');
    }
    return id;
}

QString canonicalValue(const QString &text)
{
    // QJsonDocument escapes '"', '\\' and every control character (\n, \u001b...).
    const QByteArray array = QJsonDocument(QJsonArray{text}).toJson(QJsonDocument::Compact);
    return QString::fromUtf8(array.mid(1, array.size() - 2));
}

}  // namespace imualign::db
