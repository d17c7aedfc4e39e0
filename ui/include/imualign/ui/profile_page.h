#pragma once
// The engineering view's profile viewer: a built-in profile (default, short)
// or a file, shown as the run will do it (the expanded plan: every window's
// axis, rate, acceleration, settle criteria and averaging, with the operator's
// remount prompts where the axis changes), its averaging settings and limits,
// and its validation against the station in use (the checks `imualign run`
// makes, each problem naming the profile key). "Use for runs" hands a valid
// profile to the operator view, audited and remembered (QSettings).

#include "imualign/core/profile.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QFormLayout;
class QFrame;
class QLabel;
class QPushButton;
class QTableWidget;

namespace imualign::ui {

class EngineerSession;

class ProfilePage : public QWidget {
    Q_OBJECT
public:
    ProfilePage(EngineerSession *session, const QString &profile_in_use, const QString &station_path, QWidget *parent = nullptr);

    // Shows a profile: a built-in name or a file path.
    void showProfile(const QString &profile);
    // Validates the shown profile against this station file (empty: built-in).
    void setStation(const QString &station_path);

    QString shownProfile() const { return shown_; }
    QString profileInUse() const { return in_use_; }
    // Why the shown profile cannot be used (unreadable, or its validation
    // problems, each naming the key); empty when it can.
    QStringList problems() const { return problems_; }
    // Makes the shown profile the one for runs (audited). Returns the reason
    // it was refused, empty when done.
    QString useForRuns();

signals:
    void profileUsed(const QString &profile);

private:
    void refresh();
    void fillPlan(const Profile &p);
    void fillDetails(const Profile &p);
    void updateUseButton();

    EngineerSession *session_;
    QString shown_;
    QString in_use_;
    QString station_path_;
    std::optional<Profile> profile_;
    QStringList problems_;

    QComboBox *source_ = nullptr;
    QLabel *subtitle_ = nullptr;
    QLabel *description_ = nullptr;
    QFrame *banner_ = nullptr;
    QLabel *banner_headline_ = nullptr;
    QLabel *banner_text_ = nullptr;
    QTableWidget *plan_ = nullptr;
    QFormLayout *averaging_ = nullptr;
    QFormLayout *limits_ = nullptr;
    QPushButton *use_ = nullptr;
    QLabel *use_note_ = nullptr;
};

// QSettings keys of the engineer's choices (the window reads them at start).
inline const QString kSettingProfile = QStringLiteral("engineering/profile");
inline const QString kSettingStation = QStringLiteral("engineering/station");

}  // namespace imualign::ui
