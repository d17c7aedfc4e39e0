#pragma once
// The simulated chamber controller: a libmodbus TCP server on its own port
// that serves a chamber map (by default resources/maps/imualign-sim-chamber.json)
// in front of core_sim's ChamberModel, run in scaled time (time_scale simulated
// seconds per real second) so a thermal step takes seconds in tests and demos.
// Writes to the map's set_point, ramp_rate and run take effect at once; the
// process value, status bits and alarm code refresh every tick; the map's
// "expect" registers read what the map expects. Faults come through the
// registers in sim_chamber_registers.h or the setters below.
//
// Runs on its own thread; every public function is thread-safe.

#include "imualign/core/chamber_model.h"
#include "imualign/devices/chamber_map.h"
#include "imualign/devices/device_error.h"

#include <memory>
#include <string>

namespace imualign::devices {

struct SimChamberOptions {
    std::string host = "127.0.0.1";
    int port = 0;                  // 0: the kernel picks a free port (see SimChamber::port())
    double time_scale = 1.0;       // simulated seconds per real second (> 0)
    double tick_hz = 50.0;         // model steps per real second
    ChamberModelParams model;
    ChamberMap map;                // defaultChamberMap() unless replaced
    int reply_delay_ms = 0;        // fault from the start: every reply this late
    bool no_reply = false;         // fault from the start: never reply
    // Fault: the controller raises its alarm (code 3, it stops) this many
    // chamber seconds after a client first writes the set point (a run's
    // first command), once; < 0: never.
    double alarm_at_s = -1;

    SimChamberOptions();
};

class SimChamber {
public:
    explicit SimChamber(SimChamberOptions options);
    ~SimChamber();
    SimChamber(const SimChamber &) = delete;
    SimChamber &operator=(const SimChamber &) = delete;

    // Binds and serves on a thread; returns once the server accepts requests.
    Status start();
    void stop();
    int port() const;

    ChamberModel model() const;    // a copy of the physics' state now
    // Fault injection at run time (same effect as the fault registers).
    void setDoorOpen(bool open);
    void injectAlarm();
    void dropReplies(int count);   // 65535 = all until cleared with 0
    void setReplyDelayMs(int ms);

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace imualign::devices
