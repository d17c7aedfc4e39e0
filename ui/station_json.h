#pragma once
// Private to ui/: the station file as the device-settings page edits it, in
// JSON (QtCore only). The page never checks a value itself: it writes what
// was typed into the station's JSON and runs the real loader
// (devices::parseStationConfig) on the result, so the GUI and `imualign`
// accept and refuse exactly the same files.

#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <map>

namespace imualign::ui::detail {

// Sets the value at a dotted key path ("table.tcp.port", "fixture.slots[2].baud"),
// creating objects on the way (array elements must exist).
void setJsonPath(QJsonObject &root, const QString &path, const QJsonValue &value);
QJsonValue jsonPath(const QJsonObject &root, const QString &path);

// What a person typed, as JSON: an integer when it reads as one, else the
// text itself (the loader then names the key and the rule).
QJsonValue typedInteger(const QString &text);

// Every leaf as "key path" -> compact JSON text.
std::map<QString, QString> flattenJson(const QJsonObject &root);
// "key: old -> new" for every leaf that differs ("(absent)" for a missing one).
QStringList jsonChanges(const QJsonObject &before, const QJsonObject &after);

// The file's relative paths (table.register_map, database.path) made valid
// from another folder: absolute, and the compiled-in simulator map as "builtin".
QJsonObject rebasedStation(QJsonObject station, const QString &from_dir, const QString &to_dir);

}  // namespace imualign::ui::detail
