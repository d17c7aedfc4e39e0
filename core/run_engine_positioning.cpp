// The run engine on a two-axis table (core/table_geometry.h): every window's
// pose planned before anything moves, the positioning move that replaces the
// mount prompt, both axes read and watched, and each window's rotation vector
// from the positions the table measured.
#include "run_engine_private.h"

#include "imualign/core/errors.h"

#include <cmath>

namespace imualign {
namespace {

const char *axisName(int axis) { return axis == 0 ? "outer axis" : "inner axis"; }

double angleOffDeg(double a_deg, double b_deg)
{
    const double d = std::fmod(a_deg - b_deg + 540.0, 360.0) - 180.0;
    return std::abs(d);
}

}  // namespace

// Every window's pose; a direction the table cannot reach is refused before
// anything moves (PreconditionError naming the step).
void RunEngine::planPoses()
{
    const TableGeometry &g = *setup_->geometry;
    if (const auto problems = validateProfileOnTable(setup_->profile, g); !problems.empty()) {
        std::string all;
        for (const std::string &p : problems)
            all += (all.empty() ? "" : "; ") + p;
        throw PreconditionError("profile '" + setup_->profile.name + "': " + all);
    }
    for (const PlannedWindow &w : plan_)
        poses_.push_back(*poseFor(g, w.axis_fixture));
}

// Both axes, each checked for an alarm (the watchdog, a fault, the e-stop on
// either stops the run); the reading of the turning axis in the pose's sense,
// in motion when either axis is, enabled when both are.
TableReading RunEngine::readBothAxes()
{
    TableReading (&axes)[2] = axes_read_;
    for (int k = 0; k < 2; ++k) {
        if (PortStatus s = table_.readAxis(k, axes[k]); !s)
            throw Fault{FailureCode::TableComms, std::string("table: ") + axisName(k) + ": " + s.error};
        if (const std::string alarm = axes[k].alarm(); !alarm.empty()) {
            const TableReading &r = axes[k];
            const FailureCode code = r.estop       ? FailureCode::Estop
                                     : r.door_open ? FailureCode::Interlock
                                     : r.watchdog  ? FailureCode::Watchdog
                                                   : FailureCode::TableFault;
            throw Fault{code, std::string("table: ") + axisName(k) + ": " + alarm};
        }
    }
    const int turning = pose_ ? pose_->turning : 0;
    TableReading r = axes[turning];
    r.measured_rate_dps *= pose_ ? pose_->rate_sign : 1.0;
    r.in_motion = axes[0].in_motion || axes[1].in_motion;
    r.enabled = axes[0].enabled && axes[1].enabled;
    return r;
}

// The table to rest, the held axis to its position (the turning axis stays
// where it is: it does not change the direction), in position awaited; no
// prompt: nobody touches the fixture.
void RunEngine::position(std::size_t i, const PlannedWindow &w)
{
    enter(RunState::Orient);
    if (commanded_rate_ != 0) {
        command(0, w.accel_dps2);
        commanded_rate_ = 0;
    }
    waitForRest(w.settle.timeout_s);
    const TablePose &to = poses_[i];
    const int held = 1 - to.turning;
    const PositioningSpec &ps = setup_->positioning;
    if (PortStatus s = table_.moveAxisTo(held, to.hold_deg[held], ps.rate_dps, ps.accel_dps2); !s)
        throw Fault{FailureCode::TableComms, std::string("table: ") + axisName(held) + ": " + s.error};
    awaitInPosition(held, to.hold_deg[held]);
    pose_ = to;
    const std::string text = std::string(axisName(to.turning)) + " turns, " + axisName(held) + " held at " +
                             formatFixed(axes_read_[held].position_deg, 4) + " deg: about " + vectorText(windowAxisFixture(i)) +
                             (fixtureAxisVector(w.axis) ? " (" + w.axis + ")" : std::string());
    notify(EngineEvent::Kind::Info, "positioned: " + text);
    record([&] { sink_.event("positioned", text); });
}

// In position: the axis reports it and its measured position lies within the
// tolerance of the target, continuously for the settle time, within the
// timeout from the move command (else the run faults: settle_timeout).
void RunEngine::awaitInPosition(int axis, double target_deg)
{
    const PositioningSpec &ps = setup_->positioning;
    const std::int64_t deadline = clock_.nowNs() + std::int64_t(ps.timeout_s * 1e9);
    std::int64_t inside_since = -1;
    for (;;) {
        checkAbort();
        const std::int64_t now = clock_.nowNs();
        readBothAxes();  // alarms on either axis end the move
        const TableReading &r = axes_read_[axis];
        if (r.in_position && angleOffDeg(r.position_deg, target_deg) <= ps.tolerance_deg) {
            if (inside_since < 0)
                inside_since = now;
            if (double(now - inside_since) * 1e-9 >= ps.settle_s)
                return;
        } else {
            inside_since = -1;
        }
        if (now >= deadline)
            throw Fault{FailureCode::SettleTimeout, std::string("table: ") + axisName(axis) + " not in position at " +
                                                        formatFixed(target_deg, 4) + " deg within " + formatFixed(ps.timeout_s, 1) +
                                                        " s (at " + formatFixed(r.position_deg, 4) + " deg)"};
        clock_.sleepUntilNs(std::min(deadline, now + std::int64_t(setup_->table_poll_s * 1e9)));
        pump();
    }
}

double RunEngine::positionedMinimumS(const Profile &profile, std::size_t from) const
{
    const std::vector<PlannedWindow> rest(plan_.begin() + std::ptrdiff_t(from), plan_.end());
    const double t = physicalMinimumS(profile, rest, report_.averaging);
    if (!setup_->geometry)
        return t;
    const std::vector<TablePose> poses(poses_.begin() + std::ptrdiff_t(from), poses_.end());
    return t + positioningMinimumS(poses, setup_->positioning, pose_);
}

// The window's unit rotation vector in the fixture frame, from the declared
// geometry at the positions the table last measured (the held axis' position
// picks the direction when the outer axis turns).
Eigen::Vector3d RunEngine::windowAxisFixture(std::size_t i) const
{
    const TablePose &p = poses_[i];
    return p.rate_sign * rotationAxisFixture(*setup_->geometry, p.turning, axes_read_[0].position_deg, axes_read_[1].position_deg);
}

}  // namespace imualign
