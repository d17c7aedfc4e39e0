#include "imualign/ui/operator_style.h"

namespace imualign::ui {

QString operatorViewStyleSheet()
{
    static const char *const kStyle = R"(
imualign--ui--OperatorView { background: #eef1f5; }
QLabel { color: #1f2933; }
QLabel#title { font-size: 26pt; font-weight: 700; color: #102a43; }
QLabel#subtitle { font-size: 12pt; color: #52606d; }
QFrame#panel { background: white; border: 1px solid #d9e2ec; border-radius: 10px; }
QLabel#panelTitle { font-size: 13pt; font-weight: 700; color: #334e68; letter-spacing: 1px; }
QLabel#slotLabel { font-size: 15pt; font-weight: 600; color: #486581; }
QLineEdit { font-size: 18pt; padding: 6px 10px; border: 2px solid #bcccdc; border-radius: 6px; background: #f8fafc; }
QLineEdit:focus { border-color: #2680c2; background: white; }
QLineEdit[refused="true"] { border-color: #d64545; background: #fff5f5; }
QLineEdit:disabled { color: #243b53; background: #f0f4f8; }
QLabel[role="serialError"] { color: #c62828; font-size: 13pt; font-weight: 700; }
QLabel[role="serialWhole"] { color: #243b53; font-size: 11pt; font-family: "DejaVu Sans Mono", monospace; }
QCheckBox#simulate { font-size: 15pt; font-weight: 600; spacing: 10px; min-height: 40px; }
QCheckBox#simulate::indicator { width: 24px; height: 24px; }
QCheckBox#simulate:disabled { color: #7b8794; }
QPushButton#start { font-size: 24pt; font-weight: 800; color: white; background: #1b873f; border: none; border-radius: 10px; min-height: 76px; }
QPushButton#start:disabled { background: #9fb3c8; }
QPushButton#start:focus { border: 5px solid #f0b429; }
QPushButton#nextBatch { font-size: 17pt; font-weight: 800; color: white; background: #2680c2; border: none; border-radius: 10px; min-height: 76px; }
QPushButton#nextBatch:focus { border: 5px solid #f0b429; }
QPushButton#abort { font-size: 24pt; font-weight: 800; color: white; background: #c62828; border: none; border-radius: 10px; min-height: 76px; }
QPushButton#abort:disabled { background: #d9a3a3; }
QFrame#instructionPage { background: #102a43; border-radius: 10px; }
QLabel#instruction { font-size: 24pt; font-weight: 800; color: white; }
QLabel#instructionDetail { font-size: 13pt; color: #bcccdc; }
QLabel#poseText { font-size: 15pt; font-weight: 700; color: #f0f4f8; }
QFrame#promptBanner { background: #ffb020; border-radius: 10px; }
QFrame#promptBanner QLabel { color: #1f1300; }
QLabel#promptText { font-size: 19pt; font-weight: 700; }
QLabel#promptNote { font-size: 14pt; font-weight: 600; }
QFrame#promptBanner QPushButton { font-size: 16pt; font-weight: 700; min-height: 52px; min-width: 150px; border-radius: 8px; }
QPushButton#promptContinue { background: #1f1300; color: white; }
QPushButton#promptContinue:disabled { background: #f0c870; color: #a0845a; border: 2px dashed #a0845a; }
QPushButton#promptAbort { background: white; color: #c62828; }
QFrame#faultBanner { background: #b71c1c; border-radius: 10px; }
QFrame#faultBanner QLabel { color: white; }
QLabel#faultHeadline { font-size: 26pt; font-weight: 900; }
QLabel#faultText { font-size: 14pt; }
QPushButton#faultOk { font-size: 16pt; font-weight: 700; min-height: 52px; min-width: 120px; border-radius: 8px; background: white; color: #b71c1c; }
QListWidget { font-size: 13pt; border: none; }
QListWidget::item { padding: 3px 4px; }
QProgressBar { font-size: 13pt; min-height: 30px; border: 1px solid #bcccdc; border-radius: 6px; text-align: center; background: #f0f4f8; }
QProgressBar::chunk { background: #2680c2; border-radius: 5px; }
QLabel#timeLeft { font-size: 16pt; font-weight: 600; color: #243b53; }
QLabel#stateLabel { font-size: 12pt; color: #52606d; }
QLabel#device { font-size: 12pt; }
QLabel#chamberStatus { font-size: 12pt; }
QLabel#soakHeadline { font-size: 13pt; font-weight: 600; color: #243b53; }
QLabel#soakTime { font-size: 12pt; color: #334e68; }
QLabel#soakHolding { font-size: 12pt; color: #334e68; }
QLabel#soakHolding[holding="true"] { color: #c62828; }
QLabel#backlog { font-size: 12pt; color: #52606d; }
QLabel#summary { font-size: 16pt; font-weight: 700; color: #243b53; }
QFrame#tilePass { background: #1b873f; border-radius: 12px; }
QFrame#tileFail { background: #c62828; border-radius: 12px; }
QFrame#tileNone { background: #7b8794; border-radius: 12px; }
QFrame#tilePass QLabel, QFrame#tileFail QLabel, QFrame#tileNone QLabel { color: white; }
QLabel#tileSerial { font-size: 16pt; font-weight: 700; }
QLabel#tileVerdict { font-size: 40pt; font-weight: 900; }
QLabel#tileReason { font-size: 12pt; }
QLabel#tileInstruction { font-size: 14pt; font-weight: 800; }
QLabel#tileTime { font-size: 11pt; }
QPushButton#tileMore { font-size: 12pt; font-weight: 700; min-height: 40px; padding: 0 14px; border-radius: 6px; background: white; color: #7f1d1d; }
QFrame#tilePass[stale="true"], QFrame#tileFail[stale="true"], QFrame#tileNone[stale="true"] { background: #c3cbd4; }
QFrame[stale="true"] QLabel { color: #52606d; }
QLabel#tileAngles { font-size: 11pt; font-family: "DejaVu Sans Mono", monospace; }
)";
    return QString::fromUtf8(kStyle);
}

}  // namespace imualign::ui
