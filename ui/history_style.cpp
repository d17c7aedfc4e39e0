#include "imualign/ui/history_style.h"

namespace imualign::ui {

QString historyViewStyleSheet()
{
    static const char *const kStyle = R"(
imualign--ui--HistoryView { background: #eef1f5; }
QLabel { color: #1f2933; font-size: 10pt; }
QLabel#title { font-size: 20pt; font-weight: 700; color: #102a43; }
QScrollArea, QScrollArea > QWidget > QWidget#unitPage { background: white; }
QLabel#subtitle { font-size: 10pt; color: #52606d; }
QFrame#panel { background: white; border: 1px solid #d9e2ec; border-radius: 10px; }
QLabel#filterLabel { font-size: 10pt; font-weight: 600; color: #486581; }
QLineEdit, QDateEdit, QComboBox { font-size: 10pt; padding: 4px 8px; border: 1px solid #bcccdc; border-radius: 5px; background: #f8fafc; min-height: 22px; }
QLineEdit:focus, QDateEdit:focus, QComboBox:focus { border-color: #2680c2; background: white; }
QDateEdit:disabled { color: #9aa5b1; background: #f0f4f8; }
QCheckBox { font-size: 10pt; font-weight: 600; color: #486581; }
QPushButton { font-size: 10pt; font-weight: 600; color: #243b53; background: #f0f4f8; border: 1px solid #bcccdc; border-radius: 6px; padding: 6px 14px; }
QPushButton:hover { background: #e4ebf2; }
QPushButton:disabled { color: #9aa5b1; border-color: #d9e2ec; background: #f8fafc; }
QPushButton#refresh { color: white; background: #2680c2; border: none; padding: 8px 20px; }
QPushButton#refresh:hover { background: #186faf; }
QPushButton#exportMatrix, QPushButton#certificate, QPushButton#runReport { color: white; background: #334e68; border: none; padding: 8px 16px; }
QPushButton#exportMatrix:hover, QPushButton#certificate:hover, QPushButton#runReport:hover { background: #243b53; }
QPushButton#exportMatrix:disabled, QPushButton#certificate:disabled, QPushButton#runReport:disabled { background: #bcccdc; color: #f0f4f8; }
QFrame#banner[kind="error"] { background: #b71c1c; border-radius: 8px; }
QFrame#banner[kind="info"] { background: #1b873f; border-radius: 8px; }
QFrame#banner QLabel { color: white; font-size: 11pt; font-weight: 600; }
QFrame#banner QPushButton { color: white; background: transparent; border: 1px solid rgba(255,255,255,0.6); padding: 3px 10px; }
QTableView { font-size: 10pt; border: none; border-radius: 10px; background: white; alternate-background-color: #f7f9fb;
             selection-background-color: #d6e8f7; selection-color: #102a43; }
QTableView#runTable::item { padding: 0 3px; }
QHeaderView::section { font-size: 9pt; font-weight: 700; color: #627d98; background: white; border: none;
                       border-bottom: 1px solid #d9e2ec; padding: 6px 4px; }
QTableWidget { font-size: 10pt; border: 1px solid #e4e7eb; border-radius: 6px; gridline-color: #eef1f5; }
QTableWidget#matrixM, QTableWidget#matrixMinv { font-family: "DejaVu Sans Mono", monospace; font-size: 9pt; }
QLabel#showing { font-size: 10pt; color: #52606d; }
QLabel#detailsPlaceholder { font-size: 12pt; color: #829ab1; }
QLabel#runTitle { font-size: 16pt; font-weight: 700; color: #102a43; }
QLabel#statusPill, QLabel#verdictBadge { color: white; font-size: 10pt; font-weight: 800; border-radius: 6px; padding: 4px 12px; letter-spacing: 1px; }
QLabel#verdictBadge { font-size: 14pt; padding: 4px 18px; }
QLabel#runMeta { font-size: 10pt; }
QLabel#runFailure { color: #b71c1c; font-weight: 600; }
QPushButton#unitChip { text-align: left; font-size: 10pt; padding: 6px 12px; border-radius: 6px; background: #f8fafc; min-width: 90px; }
QLabel#unitTitle { font-size: 14pt; font-weight: 700; color: #243b53; }
QLabel#unitReason { font-size: 10pt; color: #334e68; }
QLabel#noMatrix, QLabel#note { font-size: 9pt; color: #627d98; }
QLabel#sectionTitle { font-size: 9pt; font-weight: 700; color: #486581; letter-spacing: 1px; padding-top: 6px; }
QTabWidget::pane { border: none; }
QTabBar::tab { font-size: 10pt; font-weight: 600; color: #627d98; padding: 6px 16px; border: none; }
QTabBar::tab:selected { color: #102a43; border-bottom: 3px solid #2680c2; }
)";
    return QString::fromUtf8(kStyle);
}

}  // namespace imualign::ui
