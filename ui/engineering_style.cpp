#include "imualign/ui/engineering_style.h"

namespace imualign::ui {

QString engineeringViewStyleSheet()
{
    static const char *const kStyle = R"(
imualign--ui--EngineeringView { background: #eef1f5; }
QLabel { color: #1f2933; font-size: 11pt; }
QListWidget#engineeringPages { background: #102a43; border: none; border-radius: 10px; padding: 8px 0; font-size: 12pt; outline: 0; }
QListWidget#engineeringPages::item { color: #bcccdc; padding: 10px 18px; border-left: 4px solid transparent; }
QListWidget#engineeringPages::item:selected { color: white; background: #243b53; border-left: 4px solid #2680c2; font-weight: 700; }
QListWidget#engineeringPages::item:hover:!selected { background: #1c3553; }
QLabel#signedInAs { color: #829ab1; font-size: 10pt; padding: 0 18px; }
QLabel#pageTitle { font-size: 20pt; font-weight: 700; color: #102a43; }
QLabel#pageSubtitle { font-size: 11pt; color: #52606d; }
QFrame#panel { background: white; border: 1px solid #d9e2ec; border-radius: 10px; }
QLabel#panelTitle { font-size: 10pt; font-weight: 700; color: #486581; letter-spacing: 1px; }
QLabel#fieldLabel { color: #486581; font-size: 10pt; }
QLabel#description { color: #52606d; font-size: 10pt; }
QLabel#fieldValue { color: #102a43; font-size: 11pt; font-weight: 600; }
QLabel#fieldError { color: #c62828; font-size: 10pt; font-weight: 600; }
QLabel#readOnlyNote { color: #8d6e00; background: #fff6d6; border: 1px solid #f0d58c; border-radius: 6px; padding: 6px 10px; }
QFrame#okBanner { background: #e3f6e9; border: 1px solid #9bd3ad; border-radius: 8px; }
QFrame#okBanner QLabel { color: #14602c; }
QFrame#errorBanner { background: #fff0f0; border: 1px solid #f1a7a7; border-radius: 8px; }
QFrame#errorBanner QLabel { color: #a61b1b; }
QLabel#bannerHeadline { font-size: 12pt; font-weight: 700; }
QLineEdit, QComboBox { font-size: 11pt; padding: 4px 8px; border: 1px solid #bcccdc; border-radius: 5px; background: #f8fafc; min-height: 22px; }
QLineEdit:focus, QComboBox:focus { border-color: #2680c2; background: white; }
QLineEdit[refused="true"], QComboBox[refused="true"] { border: 2px solid #d64545; background: #fff5f5; }
QLineEdit:read-only { background: #f0f4f8; color: #52606d; }
QComboBox QAbstractItemView { background: white; selection-background-color: #2680c2; }
QPushButton { font-size: 11pt; padding: 6px 16px; border-radius: 6px; border: 1px solid #bcccdc; background: white; color: #243b53; }
QPushButton:hover { background: #f0f4f8; }
QPushButton:disabled { color: #9fb3c8; border-color: #d9e2ec; }
QPushButton[primary="true"] { background: #2680c2; color: white; border: none; font-weight: 700; }
QPushButton[primary="true"]:disabled { background: #9fb3c8; color: #f0f4f8; }
QTableWidget { font-size: 10pt; border: none; gridline-color: #e4e7eb; background: white; alternate-background-color: #f8fafc; selection-background-color: #d6eaf8; selection-color: #102a43; }
QHeaderView::section { background: #f0f4f8; color: #486581; font-size: 9pt; font-weight: 700; border: none; border-bottom: 1px solid #d9e2ec; padding: 6px; }
QTableCornerButton::section { background: #f0f4f8; border: none; }
QScrollArea { background: transparent; border: none; }
QScrollArea > QWidget > QWidget { background: transparent; }
)";
    return QString::fromUtf8(kStyle);
}

}  // namespace imualign::ui
