#pragma once
// The engineering view's device settings: the station file's rate-table link
// (Modbus TCP host/port/unit, or RTU serial port/baud/parity/slave; timeouts;
// register map) and each fixture slot's IMU serial port, baud and decoder.
// What is typed is written into the station's JSON and checked by the real
// station loader on every edit; its message (naming the key) is shown inline
// and marks the field. Save writes the file atomically (QSaveFile) with an
// audit event listing every change (old -> new) in the same database
// transaction; nothing is written while the loader refuses. The built-in
// station is read-only: "Save as…" writes a file, which is then the station
// in use (remembered in QSettings).

#include <QJsonObject>
#include <QWidget>

#include <map>
#include <vector>

class QComboBox;
class QFormLayout;
class QFrame;
class QGridLayout;
class QLabel;
class QLineEdit;
class QPushButton;

namespace imualign::ui {

class EngineerSession;

class StationPage : public QWidget {
    Q_OBJECT
public:
    // station_path: the file in use; empty or station::kBuiltinStation: the built-in one.
    StationPage(EngineerSession *session, const QString &station_path, QWidget *parent = nullptr);

    QString stationPath() const { return path_; }
    bool isBuiltin() const;
    // The station JSON as edited, and the loader's refusal of it (empty when accepted).
    QJsonObject editedStation() const;
    QString validationError() const { return error_; }
    // The pending changes, "key: old -> new".
    QStringList changes() const;

    // Writes the edits to the file in use (refused for the built-in station).
    // Returns why nothing was written, empty when saved.
    QString save();
    // Writes the edits to `path` and makes it the station in use.
    QString saveAs(const QString &path);
    // Reads the station file again, dropping the edits.
    void reload();

signals:
    void stationChanged(const QString &path);   // another file is in use now
    void stationSaved(const QString &path);     // the file in use has new content

private:
    struct Field {
        QString key;          // JSON key path
        QWidget *widget;
        QString initial;      // text when loaded: untouched fields are left as the file has them
        bool integer;
    };
    void buildUi();
    void load(const QString &path);
    void fillFields();
    void rebuildSlots();
    void showLinkRows();
    void bind(const QString &key, QWidget *w, bool integer);
    QString textOf(const QWidget *w) const;
    void setTextOf(QWidget *w, const QString &text);
    void validate();
    QString write(const QString &target, bool switch_to);

    EngineerSession *session_;
    QString path_;
    QByteArray bytes_;          // the file as read
    QJsonObject original_;
    QString error_;
    QString load_error_;
    std::vector<Field> fields_;

    QLabel *subtitle_ = nullptr;
    QLabel *read_only_ = nullptr;
    QFrame *banner_ = nullptr;
    QLabel *banner_text_ = nullptr;
    QComboBox *transport_ = nullptr;
    QLineEdit *host_ = nullptr;
    QLineEdit *tcp_port_ = nullptr;
    QLineEdit *unit_id_ = nullptr;
    QComboBox *rtu_path_ = nullptr;
    QComboBox *rtu_baud_ = nullptr;
    QComboBox *parity_ = nullptr;
    QLineEdit *slave_id_ = nullptr;
    QLineEdit *response_timeout_ = nullptr;
    QLineEdit *byte_timeout_ = nullptr;
    QLineEdit *map_ = nullptr;
    QFormLayout *table_form_ = nullptr;
    QGridLayout *slots_ = nullptr;
    QWidget *slots_host_ = nullptr;
    QLabel *changes_ = nullptr;
    QPushButton *save_ = nullptr;
    QPushButton *save_as_ = nullptr;
    QPushButton *revert_ = nullptr;
    bool filling_ = false;
};

}  // namespace imualign::ui
