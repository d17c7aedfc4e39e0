#pragma once
// The fixture's serial-number fields, one per slot, as a barcode scanner
// fills them: a field that takes the focus selects its text, so a scan
// replaces it (never appends to the last batch's serial); a serial too long
// for its field is shown whole below it (wrapped); a refusal shows inline in
// red under its field. The view checks the serials; this class only shows.

#include <QStringList>
#include <QWidget>

#include <vector>

class QLabel;
class QLineEdit;

namespace imualign::ui {

class SerialFields : public QWidget {
    Q_OBJECT
public:
    explicit SerialFields(int n_slots, QWidget *parent = nullptr);

    int count() const { return int(fields_.size()); }
    QLineEdit *field(int slot) const { return fields_.at(std::size_t(slot)); }
    QString serial(int slot) const;            // trimmed
    QStringList serials() const;               // every field, trimmed, slot order
    // Shows why slot's serial is refused (empty: clears the refusal).
    void setRefusal(int slot, const QString &why);
    QString refusal(int slot) const;
    // Empties every field but `keep` (-1: all) and clears the refusals.
    void clear(int keep = -1);
    void setFieldsEnabled(bool enabled);
    // The first field, focused, its text selected.
    void focusFirst();

signals:
    void returnPressed(int slot);
    void edited(int slot);  // typed or scanned into by the operator (not by clear())

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void showWhole(int slot);

    std::vector<QLineEdit *> fields_;
    std::vector<QLabel *> errors_;
    std::vector<QLabel *> wholes_;
};

}  // namespace imualign::ui
