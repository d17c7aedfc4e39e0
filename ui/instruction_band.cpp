#include "imualign/ui/instruction_band.h"

#include <QFrame>
#include <QImage>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QVBoxLayout>

namespace imualign::ui {
namespace {

constexpr int kBandHeight = 132;    // reserved: the prompt's picture and two lines of text
constexpr int kPictureHeight = 108;

}  // namespace

InstructionBand::InstructionBand(QWidget *parent) : QStackedWidget(parent)
{
    setObjectName(QStringLiteral("instructionBand"));
    setFixedHeight(kBandHeight);
    instruction_page_ = new QFrame(this);
    instruction_page_->setObjectName(QStringLiteral("instructionPage"));
    auto *row = new QHBoxLayout(instruction_page_);
    row->setContentsMargins(12, 8, 20, 8);
    row->setSpacing(16);
    // A two-axis table's pose (showPose): its picture left of the texts.
    pose_picture_ = new QLabel(instruction_page_);
    pose_picture_->setObjectName(QStringLiteral("posePicture"));
    pose_picture_->hide();
    row->addWidget(pose_picture_);
    auto *l = new QVBoxLayout;
    l->setSpacing(2);
    row->addLayout(l, 1);
    instruction_ = new QLabel(instruction_page_);
    instruction_->setObjectName(QStringLiteral("instruction"));
    instruction_->setWordWrap(true);
    pose_text_ = new QLabel(instruction_page_);
    pose_text_->setObjectName(QStringLiteral("poseText"));
    pose_text_->setWordWrap(true);
    pose_text_->hide();
    detail_ = new QLabel(instruction_page_);
    detail_->setObjectName(QStringLiteral("instructionDetail"));
    detail_->setWordWrap(true);
    l->addStretch(1);
    l->addWidget(instruction_);
    l->addWidget(pose_text_);
    l->addWidget(detail_);
    l->addStretch(1);
    addWidget(instruction_page_);
    addWidget(buildPromptPage());
    addWidget(buildFaultPage());
    setCurrentWidget(instruction_page_);
}

QFrame *InstructionBand::buildPromptPage()
{
    prompt_ = new QFrame(this);
    prompt_->setObjectName(QStringLiteral("promptBanner"));
    auto *l = new QHBoxLayout(prompt_);
    l->setContentsMargins(12, 8, 18, 8);
    l->setSpacing(16);
    prompt_picture_ = new QLabel(prompt_);
    prompt_picture_->setObjectName(QStringLiteral("promptPicture"));
    prompt_picture_->hide();
    l->addWidget(prompt_picture_);
    auto *texts = new QVBoxLayout;
    prompt_text_ = new QLabel(prompt_);
    prompt_text_->setObjectName(QStringLiteral("promptText"));
    prompt_text_->setWordWrap(true);
    prompt_note_ = new QLabel(prompt_);
    prompt_note_->setObjectName(QStringLiteral("promptNote"));
    prompt_note_->setWordWrap(true);
    texts->addStretch(1);
    texts->addWidget(prompt_text_);
    texts->addWidget(prompt_note_);
    texts->addStretch(1);
    l->addLayout(texts, 1);
    continue_ = new QPushButton(tr("Continue"), prompt_);
    continue_->setObjectName(QStringLiteral("promptContinue"));
    abort_ = new QPushButton(tr("Abort"), prompt_);
    abort_->setObjectName(QStringLiteral("promptAbort"));
    l->addWidget(continue_);
    l->addWidget(abort_);
    connect(continue_, &QPushButton::clicked, this, [this] {
        continue_->setEnabled(false);
        prompt_note_->setText(tr("Continuing…"));
        emit continueClicked();
    });
    connect(abort_, &QPushButton::clicked, this, &InstructionBand::abortClicked);
    return prompt_;
}

QFrame *InstructionBand::buildFaultPage()
{
    fault_ = new QFrame(this);
    fault_->setObjectName(QStringLiteral("faultBanner"));
    auto *l = new QHBoxLayout(fault_);
    l->setContentsMargins(18, 8, 18, 8);
    auto *texts = new QVBoxLayout;
    fault_headline_ = new QLabel(fault_);
    fault_headline_->setObjectName(QStringLiteral("faultHeadline"));
    fault_text_ = new QLabel(fault_);
    fault_text_->setObjectName(QStringLiteral("faultText"));
    fault_text_->setWordWrap(true);
    texts->addStretch(1);
    texts->addWidget(fault_headline_);
    texts->addWidget(fault_text_);
    texts->addStretch(1);
    l->addLayout(texts, 1);
    auto *ok = new QPushButton(tr("OK"), fault_);
    ok->setObjectName(QStringLiteral("faultOk"));
    ok->setToolTip(tr("Acknowledge: the band shows the next action again"));
    connect(ok, &QPushButton::clicked, this, &InstructionBand::clearBanners);
    l->addWidget(ok, 0, Qt::AlignVCenter);
    return fault_;
}

void InstructionBand::setInstruction(const QString &text, const QString &detail)
{
    instruction_->setText(text);
    detail_->setText(detail);
    detail_->setVisible(!detail.isEmpty());
}

QString InstructionBand::instruction() const { return instruction_->text(); }

void InstructionBand::showPrompt(const QString &text, const QString &picture, bool operator_answers)
{
    prompt_text_->setText(text);
    QPixmap pm(picture);
    if (!picture.isEmpty() && !pm.isNull()) {
        pm.setDevicePixelRatio(pm.height() / double(kPictureHeight));
        prompt_picture_->setPixmap(pm);
        prompt_picture_->setProperty("picture", picture);
        prompt_picture_->show();
    } else {
        prompt_picture_->setProperty("picture", QString());
        prompt_picture_->hide();
    }
    continue_->setEnabled(operator_answers);
    continue_->setToolTip(operator_answers ? QString() : tr("In simulation the simulated operator continues"));
    prompt_note_->clear();
    setCurrentWidget(prompt_);
}

void InstructionBand::showPose(const QImage &picture, const QString &text)
{
    QPixmap pm = QPixmap::fromImage(picture);
    pm.setDevicePixelRatio(pm.height() / double(kPictureHeight));
    pose_picture_->setPixmap(pm);
    pose_picture_->show();
    pose_text_->setText(text);
    pose_text_->show();
}

void InstructionBand::clearPose()
{
    pose_picture_->clear();
    pose_picture_->hide();
    pose_text_->clear();
    pose_text_->hide();
}

bool InstructionBand::poseShown() const { return !pose_picture_->isHidden(); }

void InstructionBand::setPromptNote(const QString &note) { prompt_note_->setText(note); }

void InstructionBand::showFault(const QString &headline, const QString &text)
{
    fault_headline_->setText(headline);
    fault_text_->setText(text);
    setCurrentWidget(fault_);
}

void InstructionBand::clearBanners() { setCurrentWidget(instruction_page_); }

bool InstructionBand::promptUp() const { return currentWidget() == prompt_; }

bool InstructionBand::faultUp() const { return currentWidget() == fault_; }

}  // namespace imualign::ui
