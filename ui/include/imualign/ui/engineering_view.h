#pragma once
// The engineering view: a page container (a side list of pages and the page
// shown) for the engineer role. Its own pages: the profile viewer, the
// station's device settings and the audit log; other tools (calculators,
// Allan deviation) come in through addPage(). The main window shows it only
// while an engineer is signed in (EngineerSession).

#include <QWidget>

class QLabel;
class QListWidget;
class QStackedWidget;

namespace imualign::ui {

class AuditPage;
class EngineerSession;
class ProfilePage;
class StationPage;

class EngineeringView : public QWidget {
    Q_OBJECT
public:
    // station_path: the station file in use (empty: the built-in one);
    // profile: the profile in use for runs (a file or a built-in name).
    EngineeringView(EngineerSession *session, const QString &station_path, const QString &profile, QWidget *parent = nullptr);

    // Appends a page under `title` in the side list; the view takes ownership.
    void addPage(QWidget *page, const QString &title);
    int pageCount() const;
    QWidget *page(int index) const;
    void showPage(QWidget *page);
    QWidget *currentPage() const;

    ProfilePage *profilePage() const { return profile_page_; }
    StationPage *stationPage() const { return station_page_; }
    AuditPage *auditPage() const { return audit_page_; }

signals:
    // "Use for runs" on the profile page (already audited and remembered).
    void profileChosen(const QString &profile);
    // The station file in use changed (saved as a new file; audited, remembered).
    void stationChosen(const QString &path);

private:
    void updateSignedIn();

    EngineerSession *session_;
    QListWidget *list_ = nullptr;
    QStackedWidget *stack_ = nullptr;
    QLabel *signed_in_ = nullptr;
    ProfilePage *profile_page_ = nullptr;
    StationPage *station_page_ = nullptr;
    AuditPage *audit_page_ = nullptr;
};

}  // namespace imualign::ui
