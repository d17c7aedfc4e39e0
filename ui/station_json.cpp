#include "station_json.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>

namespace imualign::ui::detail {
namespace {

struct Part {
    QString key;
    int index = -1;  // >= 0: key[index]
};

std::vector<Part> splitPath(const QString &path)
{
    std::vector<Part> parts;
    static const QRegularExpression re(QStringLiteral("^([^\\[]+)(?:\\[(\\d+)\\])?$"));
    for (const QString &p : path.split(QLatin1Char('.'))) {
        const auto m = re.match(p);
        parts.push_back({m.captured(1), m.captured(2).isEmpty() ? -1 : m.captured(2).toInt()});
    }
    return parts;
}

QJsonValue setIn(QJsonValue node, const std::vector<Part> &parts, std::size_t i, const QJsonValue &value)
{
    if (i == parts.size())
        return value;
    QJsonObject o = node.toObject();
    const Part &p = parts[i];
    if (p.index < 0) {
        o[p.key] = setIn(o.value(p.key), parts, i + 1, value);
    } else {
        QJsonArray a = o.value(p.key).toArray();
        if (p.index < a.size())
            a[p.index] = setIn(a[p.index], parts, i + 1, value);
        o[p.key] = a;
    }
    return o;
}

void flatten(const QJsonValue &v, const QString &prefix, std::map<QString, QString> &out)
{
    if (v.isObject()) {
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it)
            flatten(it.value(), prefix.isEmpty() ? it.key() : prefix + QLatin1Char('.') + it.key(), out);
    } else if (v.isArray() && !v.toArray().isEmpty() && v.toArray().first().isObject()) {
        const QJsonArray a = v.toArray();
        for (int k = 0; k < a.size(); ++k)
            flatten(a[k], QStringLiteral("%1[%2]").arg(prefix).arg(k), out);
    } else {
        // Scalars and arrays of numbers (a rotation matrix) as compact JSON.
        const QByteArray text = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
        out[prefix] = QString::fromUtf8(text.mid(1, text.size() - 2));
    }
}

}  // namespace

void setJsonPath(QJsonObject &root, const QString &path, const QJsonValue &value)
{
    root = setIn(root, splitPath(path), 0, value).toObject();
}

QJsonValue jsonPath(const QJsonObject &root, const QString &path)
{
    QJsonValue v = root;
    for (const Part &p : splitPath(path)) {
        v = v.toObject().value(p.key);
        if (p.index >= 0)
            v = v.toArray().at(p.index);
    }
    return v;
}

QJsonValue typedInteger(const QString &text)
{
    bool ok = false;
    const qlonglong n = text.trimmed().toLongLong(&ok);
    return ok ? QJsonValue(double(n)) : QJsonValue(text);
}

std::map<QString, QString> flattenJson(const QJsonObject &root)
{
    std::map<QString, QString> out;
    flatten(root, QString(), out);
    return out;
}

QStringList jsonChanges(const QJsonObject &before, const QJsonObject &after)
{
    const auto a = flattenJson(before), b = flattenJson(after);
    QStringList out;
    std::map<QString, int> keys;
    for (const auto &[k, v] : a)
        keys[k] = 0;
    for (const auto &[k, v] : b)
        keys[k] = 0;
    for (const auto &[k, unused] : keys) {
        const auto ia = a.find(k), ib = b.find(k);
        const QString va = ia == a.end() ? QStringLiteral("(absent)") : ia->second;
        const QString vb = ib == b.end() ? QStringLiteral("(absent)") : ib->second;
        if (va != vb)
            out << QStringLiteral("%1: %2 -> %3").arg(k, va, vb);
    }
    return out;
}

QJsonObject rebasedStation(QJsonObject station, const QString &from_dir, const QString &to_dir)
{
    if (QDir(from_dir).absolutePath() == QDir(to_dir).absolutePath())
        return station;
    static const QString kBuiltinMap = QStringLiteral(":/imualign/maps/imualign-sim.json");
    for (const QString &key : {QStringLiteral("table.register_map"), QStringLiteral("database.path")}) {
        const QJsonValue v = jsonPath(station, key);
        if (!v.isString() || v.toString().isEmpty() || v.toString() == QLatin1String("builtin") || QFileInfo(v.toString()).isAbsolute())
            continue;
        const QString resolved = QDir::cleanPath(QDir(from_dir).filePath(v.toString()));
        setJsonPath(station, key, resolved == kBuiltinMap ? QStringLiteral("builtin") : resolved);
    }
    return station;
}

}  // namespace imualign::ui::detail
