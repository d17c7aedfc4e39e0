#pragma once
// The operator view's one instruction band: always in the same place and of
// the same height (nothing below it moves), it shows one of three pages: the
// next action in large type ("Scan 4 serials, then START", "Hands off - table
// turning - 62 s", "Put IMU0023 in the reject bin"; on a two-axis table with
// the pose's picture and words beside it), an operator prompt (the
// mount picture, its text, the wait so far, Continue / Abort), or a fault
// (headline, what to do, OK to acknowledge). A fault or a prompt covers the
// instruction until it is acknowledged, answered or cleared.

#include <QStackedWidget>

class QFrame;
class QImage;
class QLabel;
class QPushButton;

namespace imualign::ui {

class InstructionBand : public QStackedWidget {
    Q_OBJECT
public:
    explicit InstructionBand(QWidget *parent = nullptr);

    // The instruction page's text (shown at once unless a prompt or a fault is up).
    void setInstruction(const QString &text, const QString &detail = {});
    QString instruction() const;
    // A prompt: its text, the mount picture (resource path, empty: none), and
    // whether Continue is the operator's to press (off simulation).
    void showPrompt(const QString &text, const QString &picture, bool operator_answers);
    void setPromptNote(const QString &note);
    // A two-axis table's pose beside the instruction (which stays): its
    // picture (drawn at 2x, shown as the mount pictures are) and its words;
    // it stays until clearPose().
    void showPose(const QImage &picture, const QString &text);
    void clearPose();
    bool poseShown() const;
    void showFault(const QString &headline, const QString &text);
    // Back to the instruction (a prompt answered, the next batch started).
    void clearBanners();
    bool promptUp() const;
    bool faultUp() const;

signals:
    void continueClicked();
    void abortClicked();

private:
    QFrame *buildPromptPage();
    QFrame *buildFaultPage();

    QFrame *instruction_page_ = nullptr;
    QLabel *instruction_ = nullptr;
    QLabel *detail_ = nullptr;
    QLabel *pose_picture_ = nullptr;
    QLabel *pose_text_ = nullptr;
    QFrame *prompt_ = nullptr;
    QLabel *prompt_text_ = nullptr;
    QLabel *prompt_note_ = nullptr;
    QLabel *prompt_picture_ = nullptr;
    QPushButton *continue_ = nullptr;
    QPushButton *abort_ = nullptr;
    QFrame *fault_ = nullptr;
    QLabel *fault_headline_ = nullptr;
    QLabel *fault_text_ = nullptr;
};

}  // namespace imualign::ui
