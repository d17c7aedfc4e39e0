#pragma once
// The run's steps as the operator sees them: the static capture, every window
// of the expanded profile, the computation and the safe stop with the store;
// each pending, running, done or failed, moved on by the engine's events.

#include "imualign/core/profile.h"
#include "imualign/core/run_engine.h"

#include <QListWidget>

#include <vector>

namespace imualign::ui {

class StepList : public QListWidget {
    Q_OBJECT
public:
    enum State { Pending, Running, Done, Failed };  // also each item's Qt::UserRole data

    explicit StepList(QWidget *parent = nullptr);
    // Every step pending; no profile: empty.
    void reset(const Profile *profile);
    void apply(const EngineEvent &event);
    // The run is over: the step still running (the stop and store, after a
    // fault the step it cut short is already marked failed) is done when ok.
    void finish(bool ok);
    int doneCount() const;

signals:
    void doneChanged(int done, int total);

private:
    void setState(int step, State state);
    void doneUpTo(int last);
    std::vector<State> states_;
    int windows_ = 0;
    int current_ = -1;
};

}  // namespace imualign::ui
