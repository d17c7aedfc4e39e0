#include "imualign/ui/station_page.h"

#include "engineering_widgets.h"
#include "station_json.h"

#include "imualign/db/station_audit.h"
#include "imualign/devices/station_config.h"
#include "imualign/station/station_session.h"
#include "imualign/ui/engineer_session.h"
#include "imualign/ui/profile_page.h"

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QScrollArea>
#include <QSerialPortInfo>
#include <QSettings>

#include <stdexcept>

namespace imualign::ui {

using detail::markRefused;
using detail::panel;

namespace {

const QStringList kBauds = {QStringLiteral("9600"), QStringLiteral("19200"), QStringLiteral("38400"), QStringLiteral("57600"),
                            QStringLiteral("115200"), QStringLiteral("230400"), QStringLiteral("460800"), QStringLiteral("921600"),
                            QStringLiteral("1000000"), QStringLiteral("2000000")};

// Serial ports the system knows (a pty is not listed: the combo is editable).
QStringList systemPorts()
{
    QStringList out;
    for (const QSerialPortInfo &p : QSerialPortInfo::availablePorts())
        out << p.systemLocation();
    out.sort();
    return out;
}

QComboBox *editableCombo(const QStringList &items, const QString &name, QWidget *parent)
{
    auto *c = new QComboBox(parent);
    c->setObjectName(name);
    c->setEditable(true);
    c->setInsertPolicy(QComboBox::NoInsert);
    c->addItems(items);
    return c;
}

QLineEdit *lineEdit(const QString &name, QWidget *parent, int width = 0)
{
    auto *e = new QLineEdit(parent);
    e->setObjectName(name);
    if (width)
        e->setMaximumWidth(width);
    return e;
}

QLabel *fieldLabel(const QString &text, QWidget *parent)
{
    auto *l = new QLabel(text, parent);
    l->setObjectName(QStringLiteral("fieldLabel"));
    l->setMinimumHeight(30);  // centred on its field's height
    l->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    return l;
}

QString jsonText(const QJsonValue &v, const QString &fallback)
{
    if (v.isString())
        return v.toString();
    if (v.isDouble())
        return QString::number(v.toDouble(), 'g', 12);
    return fallback;
}

}  // namespace

StationPage::StationPage(EngineerSession *session, const QString &station_path, QWidget *parent) : QWidget(parent), session_(session)
{
    setObjectName(QStringLiteral("stationPage"));
    buildUi();
    load(station_path);
}

bool StationPage::isBuiltin() const { return path_.isEmpty() || path_ == station::kBuiltinStation; }

void StationPage::buildUi()
{
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(4, 0, 4, 0);
    root->setSpacing(12);

    auto *top = new QHBoxLayout;
    top->addLayout(detail::pageHeader(this, tr("Device settings"), &subtitle_), 1);
    revert_ = new QPushButton(tr("Revert"), this);
    revert_->setObjectName(QStringLiteral("stationRevert"));
    save_as_ = new QPushButton(tr("Save as…"), this);
    save_as_->setObjectName(QStringLiteral("stationSaveAs"));
    save_ = new QPushButton(tr("Save"), this);
    save_->setObjectName(QStringLiteral("stationSave"));
    save_->setProperty("primary", true);
    save_->setMinimumWidth(120);
    for (QPushButton *b : {revert_, save_as_, save_})
        top->addWidget(b, 0, Qt::AlignTop);
    root->addLayout(top);

    read_only_ = new QLabel(this);
    read_only_->setObjectName(QStringLiteral("readOnlyNote"));
    read_only_->setWordWrap(true);
    root->addWidget(read_only_);

    banner_ = new QFrame(this);
    banner_->setObjectName(QStringLiteral("okBanner"));
    {
        auto *l = new QVBoxLayout(banner_);
        l->setContentsMargins(14, 8, 14, 8);
        banner_text_ = new QLabel(banner_);
        banner_text_->setObjectName(QStringLiteral("stationError"));
        banner_text_->setWordWrap(true);
        banner_text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
        l->addWidget(banner_text_);
    }
    root->addWidget(banner_);

    auto *columns = new QHBoxLayout;
    columns->setSpacing(12);

    // ---- rate table: one form, the rows of the link not in use hidden ----
    QVBoxLayout *table_body = nullptr;
    QFrame *table_panel = panel(tr("Rate table (Modbus)"), table_body, this);
    table_form_ = new QFormLayout;
    table_form_->setHorizontalSpacing(14);
    table_form_->setVerticalSpacing(7);
    table_form_->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    transport_ = new QComboBox(table_panel);
    transport_->setObjectName(QStringLiteral("tableTransport"));
    transport_->addItem(tr("TCP (Ethernet)"), QStringLiteral("tcp"));
    transport_->addItem(tr("RTU (serial line)"), QStringLiteral("rtu"));
    host_ = lineEdit(QStringLiteral("tableHost"), table_panel);
    tcp_port_ = lineEdit(QStringLiteral("tablePort"), table_panel, 120);
    unit_id_ = lineEdit(QStringLiteral("tableUnitId"), table_panel, 120);
    rtu_path_ = editableCombo(systemPorts(), QStringLiteral("tableRtuPort"), table_panel);
    rtu_baud_ = editableCombo(kBauds, QStringLiteral("tableRtuBaud"), table_panel);
    rtu_baud_->setMaximumWidth(160);
    parity_ = new QComboBox(table_panel);
    parity_->setObjectName(QStringLiteral("tableRtuParity"));
    parity_->addItem(tr("none (N)"), QStringLiteral("N"));
    parity_->addItem(tr("even (E)"), QStringLiteral("E"));
    parity_->addItem(tr("odd (O)"), QStringLiteral("O"));
    parity_->setMaximumWidth(160);
    slave_id_ = lineEdit(QStringLiteral("tableSlaveId"), table_panel, 120);
    response_timeout_ = lineEdit(QStringLiteral("tableResponseTimeout"), table_panel, 120);
    byte_timeout_ = lineEdit(QStringLiteral("tableByteTimeout"), table_panel, 120);
    auto *map_row = new QHBoxLayout;
    map_ = lineEdit(QStringLiteral("tableRegisterMap"), table_panel);
    map_->setMinimumWidth(150);
    map_->setToolTip(tr("A register map file (relative to the station file's folder), or “builtin” for the simulator's map"));
    auto *browse = new QPushButton(tr("…"), table_panel);
    browse->setObjectName(QStringLiteral("tableRegisterMapBrowse"));
    browse->setToolTip(tr("Choose a register map file"));
    map_row->addWidget(map_, 1);
    map_row->addWidget(browse);
    table_form_->addRow(fieldLabel(tr("Link"), table_panel), transport_);
    table_form_->addRow(fieldLabel(tr("Host"), table_panel), host_);
    table_form_->addRow(fieldLabel(tr("TCP port"), table_panel), tcp_port_);
    table_form_->addRow(fieldLabel(tr("Unit id"), table_panel), unit_id_);
    table_form_->addRow(fieldLabel(tr("Serial port"), table_panel), rtu_path_);
    table_form_->addRow(fieldLabel(tr("Baud"), table_panel), rtu_baud_);
    table_form_->addRow(fieldLabel(tr("Parity"), table_panel), parity_);
    table_form_->addRow(fieldLabel(tr("Slave id"), table_panel), slave_id_);
    table_form_->addRow(fieldLabel(tr("Response timeout (ms)"), table_panel), response_timeout_);
    table_form_->addRow(fieldLabel(tr("Byte timeout (ms)"), table_panel), byte_timeout_);
    table_form_->addRow(fieldLabel(tr("Register map"), table_panel), map_row);
    table_body->addLayout(table_form_);
    table_body->addStretch(1);
    columns->addWidget(table_panel, 4);

    // ---- fixture ----
    QVBoxLayout *fx_body = nullptr;
    QFrame *fx_panel = panel(tr("Fixture: IMU serial ports"), fx_body, this);
    slots_host_ = new QWidget(fx_panel);
    slots_ = new QGridLayout(slots_host_);
    slots_->setContentsMargins(0, 0, 0, 0);
    slots_->setHorizontalSpacing(10);
    slots_->setVerticalSpacing(6);
    auto *scroll = new QScrollArea(fx_panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(slots_host_);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    fx_body->addWidget(scroll, 1);
    auto *note = new QLabel(tr("Pick a port or type its path (a pseudo-terminal such as /dev/pts/7 is not listed)."), fx_panel);
    note->setObjectName(QStringLiteral("fieldLabel"));
    note->setWordWrap(true);
    fx_body->addWidget(note);
    columns->addWidget(fx_panel, 7);
    root->addLayout(columns, 1);

    QVBoxLayout *ch_body = nullptr;
    QFrame *ch_panel = panel(tr("Changes to save"), ch_body, this);
    changes_ = new QLabel(ch_panel);
    changes_->setObjectName(QStringLiteral("stationChanges"));
    changes_->setWordWrap(true);
    changes_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    changes_->setStyleSheet(QStringLiteral("font-family: 'DejaVu Sans Mono', monospace; font-size: 10pt; color: #243b53;"));
    ch_body->addWidget(changes_);
    root->addWidget(ch_panel);

    connect(transport_, &QComboBox::currentIndexChanged, this, [this] {
        showLinkRows();
        validate();
    });
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Register map"), QString(), tr("Register maps (*.json);;All files (*)"));
        if (!f.isEmpty())
            map_->setText(f);
    });
    connect(save_, &QPushButton::clicked, this, [this] {
        if (const QString why = save(); !why.isEmpty())
            changes_->setText(why);
    });
    connect(save_as_, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getSaveFileName(this, tr("Save the station file as"), QString(), tr("Station files (*.json)"));
        if (f.isEmpty())
            return;
        if (const QString why = saveAs(f); !why.isEmpty())
            changes_->setText(why);
    });
    connect(revert_, &QPushButton::clicked, this, &StationPage::reload);
    connect(session_, &EngineerSession::changed, this, &StationPage::validate);
}

void StationPage::load(const QString &path)
{
    path_ = path.isEmpty() ? station::kBuiltinStation : path;
    load_error_.clear();
    QFile f(path_);
    if (!f.open(QIODevice::ReadOnly)) {
        load_error_ = tr("station %1: cannot read: %2").arg(path_, f.errorString());
        bytes_.clear();
    } else {
        bytes_ = f.readAll();
    }
    QJsonParseError perr;
    original_ = QJsonDocument::fromJson(bytes_, &perr).object();
    if (load_error_.isEmpty() && perr.error != QJsonParseError::NoError)
        load_error_ = tr("station %1: not a JSON object: %2").arg(path_, perr.errorString());
    fillFields();
}

void StationPage::reload() { load(path_); }

void StationPage::showLinkRows()
{
    const bool tcp = transport_->currentData().toString() == QLatin1String("tcp");
    for (QWidget *w : {static_cast<QWidget *>(host_), static_cast<QWidget *>(tcp_port_), static_cast<QWidget *>(unit_id_)})
        table_form_->setRowVisible(w, tcp);
    for (QWidget *w : {static_cast<QWidget *>(rtu_path_), static_cast<QWidget *>(rtu_baud_), static_cast<QWidget *>(parity_),
                       static_cast<QWidget *>(slave_id_)})
        table_form_->setRowVisible(w, !tcp);
}

void StationPage::bind(const QString &key, QWidget *w, bool integer)
{
    fields_.push_back({key, w, textOf(w), integer});
    if (auto *e = qobject_cast<QLineEdit *>(w))
        connect(e, &QLineEdit::textChanged, this, &StationPage::validate, Qt::UniqueConnection);
    else if (auto *c = qobject_cast<QComboBox *>(w))
        connect(c, &QComboBox::currentTextChanged, this, &StationPage::validate, Qt::UniqueConnection);
}

QString StationPage::textOf(const QWidget *w) const
{
    if (auto *e = qobject_cast<const QLineEdit *>(w))
        return e->text();
    if (auto *c = qobject_cast<const QComboBox *>(w))
        return c->isEditable() ? c->currentText() : c->currentData().toString();
    return {};
}

void StationPage::setTextOf(QWidget *w, const QString &text)
{
    if (auto *e = qobject_cast<QLineEdit *>(w)) {
        e->setText(text);
    } else if (auto *c = qobject_cast<QComboBox *>(w)) {
        if (c->isEditable()) {
            c->setCurrentText(text);
        } else {
            const int i = c->findData(text);
            c->setCurrentIndex(i < 0 ? 0 : i);
        }
    }
}

void StationPage::fillFields()
{
    filling_ = true;
    fields_.clear();
    const QJsonObject &o = original_;
    auto put = [&](QWidget *w, const QString &key, const QString &fallback, bool integer) {
        setTextOf(w, jsonText(detail::jsonPath(o, key), fallback));
        bind(key, w, integer);
    };
    put(transport_, QStringLiteral("table.transport"), QStringLiteral("tcp"), false);
    put(host_, QStringLiteral("table.tcp.host"), QString(), false);
    put(tcp_port_, QStringLiteral("table.tcp.port"), QStringLiteral("502"), true);
    put(unit_id_, QStringLiteral("table.tcp.unit_id"), QStringLiteral("1"), true);
    put(rtu_path_, QStringLiteral("table.rtu.path"), QString(), false);
    put(rtu_baud_, QStringLiteral("table.rtu.baud"), QStringLiteral("115200"), true);
    put(parity_, QStringLiteral("table.rtu.parity"), QStringLiteral("N"), false);
    put(slave_id_, QStringLiteral("table.rtu.slave_id"), QStringLiteral("1"), true);
    put(response_timeout_, QStringLiteral("table.response_timeout_ms"), QStringLiteral("200"), true);
    put(byte_timeout_, QStringLiteral("table.byte_timeout_ms"), QStringLiteral("50"), true);
    put(map_, QStringLiteral("table.register_map"), QString(), false);
    showLinkRows();
    rebuildSlots();

    const bool builtin = isBuiltin();
    subtitle_->setText(builtin ? tr("The built-in station: %1").arg(o.value(QLatin1String("name")).toString())
                               : tr("Station file %1").arg(QDir::toNativeSeparators(path_)));
    read_only_->setText(tr("The built-in station is read-only: “Save as…” writes your settings to a station file, "
                           "which the station then uses (and remembers)."));
    read_only_->setVisible(builtin);
    filling_ = false;
    validate();
}

void StationPage::rebuildSlots()
{
    while (QLayoutItem *it = slots_->takeAt(0)) {
        delete it->widget();
        delete it;
    }
    const QStringList ports = systemPorts();
    const QJsonArray arr = detail::jsonPath(original_, QStringLiteral("fixture.slots")).toArray();
    int col = 0;
    for (const QString &h : {tr("Slot"), tr("Serial port"), tr("Baud"), tr("Decoder")}) {
        auto *l = fieldLabel(h, slots_host_);
        l->setStyleSheet(QStringLiteral("font-weight: 700;"));
        slots_->addWidget(l, 0, col++);
    }
    for (int k = 0; k < arr.size(); ++k) {
        const QString where = QStringLiteral("fixture.slots[%1]").arg(k);
        auto *label = new QLabel(tr("Slot %1").arg(k + 1), slots_host_);
        label->setObjectName(QStringLiteral("fieldValue"));
        auto *port = editableCombo(ports, QStringLiteral("slotPort%1").arg(k), slots_host_);
        port->setMinimumWidth(190);
        auto *baud = editableCombo(kBauds, QStringLiteral("slotBaud%1").arg(k), slots_host_);
        baud->setMinimumWidth(105);
        baud->setMaximumWidth(130);
        auto *decoder = new QComboBox(slots_host_);
        decoder->setObjectName(QStringLiteral("slotDecoder%1").arg(k));
        decoder->addItem(tr("binary frame"), QStringLiteral("binary"));
        decoder->addItem(tr("text lines"), QStringLiteral("text"));
        slots_->addWidget(label, k + 1, 0);
        slots_->addWidget(port, k + 1, 1);
        slots_->addWidget(baud, k + 1, 2);
        slots_->addWidget(decoder, k + 1, 3);
        setTextOf(port, jsonText(detail::jsonPath(original_, where + QStringLiteral(".port")), QString()));
        setTextOf(baud, jsonText(detail::jsonPath(original_, where + QStringLiteral(".baud")), QStringLiteral("921600")));
        setTextOf(decoder, jsonText(detail::jsonPath(original_, where + QStringLiteral(".decoder")), QStringLiteral("binary")));
        bind(where + QStringLiteral(".port"), port, false);
        bind(where + QStringLiteral(".baud"), baud, true);
        bind(where + QStringLiteral(".decoder"), decoder, false);
    }
    slots_->setColumnStretch(1, 1);
    slots_->setRowStretch(int(arr.size()) + 1, 1);
}

QJsonObject StationPage::editedStation() const
{
    QJsonObject o = original_;
    for (const Field &f : fields_) {
        const QString text = textOf(f.widget);
        if (text == f.initial)
            continue;  // untouched: as the file has it (or absent, for the loader's default)
        detail::setJsonPath(o, f.key, f.integer ? detail::typedInteger(text) : QJsonValue(text));
    }
    return o;
}

QStringList StationPage::changes() const { return detail::jsonChanges(original_, editedStation()); }

void StationPage::validate()
{
    if (filling_)
        return;
    error_ = load_error_;
    if (error_.isEmpty()) {
        const QByteArray json = QJsonDocument(editedStation()).toJson();
        const QString base = QFileInfo(path_).absolutePath();
        const devices::Outcome<devices::StationConfig> cfg = devices::parseStationConfig(json, path_, base);
        if (!cfg)
            error_ = QString::fromStdString(cfg.error().message());
    }
    // The loader names the key in quotes: mark that field.
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("'([A-Za-z0-9_.\\[\\]]+)'")).match(error_);
    const QString key = m.hasMatch() ? m.captured(1) : QString();
    for (const Field &f : fields_) {
        const bool bad = !key.isEmpty() && (f.key == key || key.startsWith(f.key + QLatin1Char('.')));
        markRefused(f.widget, bad);
        f.widget->setToolTip(bad ? error_ : QString());
    }
    const bool ok = error_.isEmpty();
    banner_->setObjectName(ok ? QStringLiteral("okBanner") : QStringLiteral("errorBanner"));
    banner_->style()->unpolish(banner_);
    banner_->style()->polish(banner_);
    banner_text_->style()->unpolish(banner_text_);
    banner_text_->style()->polish(banner_text_);
    banner_text_->setText(ok ? tr("✓  The station loader accepts these settings (the same check as imualign run --station).")
                             : tr("✗  %1").arg(error_));
    const QStringList diff = ok || load_error_.isEmpty() ? changes() : QStringList();
    changes_->setText(diff.isEmpty() ? tr("No changes.") : diff.join(QLatin1Char('\n')));
    const bool signed_in = session_->signedIn();
    save_->setEnabled(ok && !diff.isEmpty() && !isBuiltin() && signed_in);
    save_as_->setEnabled(ok && signed_in);
    revert_->setEnabled(!diff.isEmpty());
}

QString StationPage::save()
{
    if (isBuiltin())
        return tr("Not saved: the built-in station is read-only; use “Save as…”.");
    return write(path_, false);
}

QString StationPage::saveAs(const QString &path) { return write(QFileInfo(path).absoluteFilePath(), true); }

QString StationPage::write(const QString &target, bool switch_to)
{
    validate();
    if (!error_.isEmpty())
        return tr("Not saved: %1").arg(error_);
    const QString from_dir = QFileInfo(path_).absolutePath();
    const QString to_dir = QFileInfo(target).absolutePath();
    const QJsonObject edited = detail::rebasedStation(editedStation(), from_dir, to_dir);
    const QByteArray out = QJsonDocument(edited).toJson(QJsonDocument::Indented);
    // The loader must accept the file as it will be read, from its own folder.
    if (const devices::Outcome<devices::StationConfig> cfg = devices::parseStationConfig(out, target, to_dir); !cfg)
        return tr("Not saved: %1").arg(QString::fromStdString(cfg.error().message()));
    const QStringList diff = detail::jsonChanges(original_, edited);
    if (!switch_to && diff.isEmpty())
        return tr("Nothing to save.");
    const QString from = isBuiltin() ? QStringLiteral("the built-in station") : QStringLiteral("station file ") + path_;
    const QString message = switch_to ? QStringLiteral("%1 saved as station file %2 (now used for runs); changes: %3")
                                             .arg(from, target, diff.isEmpty() ? QStringLiteral("none") : diff.join(QStringLiteral("; ")))
                                       : QStringLiteral("station file %1: %2").arg(target, diff.join(QStringLiteral("; ")));
    const bool existed = QFileInfo::exists(target);
    QByteArray previous;
    if (existed) {
        QFile f(target);
        if (f.open(QIODevice::ReadOnly))
            previous = f.readAll();
    }
    bool written = false;
    const QString remembered = QSettings().value(kSettingStation).toString();
    const QString error = session_->recordChange(db::audit::kStationSettings, message, [&] {
        QSaveFile f(target);
        if (!f.open(QIODevice::WriteOnly) || f.write(out) != out.size() || !f.commit())
            throw std::runtime_error(QStringLiteral("cannot write '%1': %2").arg(target, f.errorString()).toStdString());
        written = true;
        if (switch_to)
            QSettings().setValue(kSettingStation, target);
    });
    if (!error.isEmpty()) {
        if (written) {  // the audit event did not commit: put the file back as it was
            if (existed) {
                QSaveFile f(target);
                if (f.open(QIODevice::WriteOnly) && f.write(previous) == previous.size())
                    f.commit();
            } else {
                QFile::remove(target);
            }
            if (switch_to)
                QSettings().setValue(kSettingStation, remembered);
        }
        return tr("Not saved: %1").arg(error);
    }
    load(target);
    if (switch_to)
        emit stationChanged(target);
    else
        emit stationSaved(target);
    return {};
}

}  // namespace imualign::ui
