#pragma once
// Shared pieces of the engineering pages (private to ui/): a number field a
// person types into (parsed with '.' as the decimal point whatever the
// locale, refused inline with the field's name and the rule it breaks), a
// result row, the pages' panels and their style sheet.

#include <QCoreApplication>
#include <QString>
#include <QWidget>

#include <optional>

class QFrame;
class QGridLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QVBoxLayout;
class QBoxLayout;
class QResizeEvent;

namespace imualign::ui {

enum class NumberDomain { Any, Positive, NonNegative };

// The value of `text`, or why it is refused ("'abc' is not a number"), in the
// words the CLI uses for the same rule. Locale-independent; NaN and infinity
// are refused; an empty text is "required".
struct ParsedNumber {
    std::optional<double> value;
    QString problem;
};
ParsedNumber parseTypedNumber(const QString &text, NumberDomain domain);

// One input row in a grid: name and symbol | line edit | unit, and under the
// edit a red line naming the problem (hidden when there is none). The edit's
// object name is `key` (the CLI option's name), the error label's key + "Error".
class NumberField {
public:
    NumberField(QGridLayout *grid, int row, const QString &name, const QString &unit, NumberDomain domain,
                const QString &key, const QString &initial, QWidget *parent);

    // Parses the edit; on a problem shows "<name>: <problem>" and returns empty.
    std::optional<double> read();
    // A rule between fields (e.g. the clearance): shown like a parse problem.
    void refuse(const QString &problem);
    void clearError();
    void setText(const QString &text);
    void setEnabled(bool on);
    bool optional = false;  // an empty text is allowed (read() returns empty, no error)

    QLineEdit *edit = nullptr;
    QLabel *error = nullptr;
    QString name;

private:
    NumberDomain domain_;
};

// One output row: label | formula (muted) | value (bold, with its unit).
struct ResultRow {
    ResultRow(QGridLayout *grid, int row, const QString &label, const QString &formula, const QString &key,
              QWidget *parent);
    void show(const QString &value_with_unit);
    void clear();  // an em dash: no stale number survives a bad input
    void setVisible(bool on);
    QLabel *label = nullptr;
    QLabel *formula = nullptr;
    QLabel *value = nullptr;
};

// A white rounded panel with an upper-case title, as the operator view's.
QFrame *enginePanel(const QString &title, QVBoxLayout *&body, QWidget *parent);

// A form's frame: a title row (title, subtitle, the example button at the
// right), then an inputs column and a results column.
// Two columns side by side when there is room for both, else one above the
// other (the window may be 1280 px wide with the engineering side list): its
// minimum width is the wider column's, never their sum.
class ResponsiveRow : public QWidget {
public:
    ResponsiveRow(QWidget *first, QWidget *second, int first_stretch, int second_stretch, QWidget *parent);
    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;
    bool stacked() const;

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void arrange(int width);
    QWidget *first_;
    QWidget *second_;
    QBoxLayout *box_;
};

struct FormLayout {
    QVBoxLayout *inputs = nullptr;
    QVBoxLayout *results = nullptr;
    QPushButton *example = nullptr;
};
// A grid of NumberFields (label, edit, unit, error rows) appended to a panel's body.
QGridLayout *addFieldGrid(QVBoxLayout *body);

FormLayout makeFormLayout(QWidget *form, const QString &title, const QString &subtitle, const QString &example_text,
                          const QString &example_key);

// Marks a result area valid (status in the normal colour) or invalid (headline
// greyed, status red with the reason).
void setInvalid(QLabel *headline, QLabel *status, bool invalid, const QString &status_text);

// The engineering pages' look (operator view's palette, smaller type).
QString engineeringPageStyleSheet();

}  // namespace imualign::ui
