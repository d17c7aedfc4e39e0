#pragma once
// `imualign run --simulate` and the GUI's Simulate: imualign-sim as a child process with real
// transports (Modbus TCP on a free loopback port, one pty per unit), stopped
// when this object goes away, whatever happened (and by the kernel when this
// process dies: PR_SET_PDEATHSIG).

#include <QProcess>
#include <QString>
#include <QStringList>

#include <vector>

namespace imualign::station {

struct SimChildOptions {
    int units = 1;
    quint64 seed = 1;
    QString truth_path;            // --truth for the child
    QStringList extra_args;        // --sim-arg values, passed through
    QString executable;            // empty: simExecutablePath()
    bool chamber = false;          // also serve a simulated chamber (--chamber-tcp on a free loopback port)
};

class SimChild {
public:
    SimChild() = default;
    ~SimChild();  // SIGTERM, then SIGKILL after 3 s
    SimChild(const SimChild &) = delete;
    SimChild &operator=(const SimChild &) = delete;

    // Starts the child and waits (10 s at most) until it prints its port,
    // every pty and, with a chamber, the chamber's port and time scale. Returns an error message, empty on success.
    QString start(const SimChildOptions &options);
    void stop();

    int modbusPort() const { return port_; }
    int chamberPort() const { return chamber_port_; }               // 0: no chamber
    double chamberTimeScale() const { return chamber_time_scale_; }  // as the simulator reports it
    const std::vector<QString> &imuPorts() const { return imu_ports_; }
    QString portDir() const { return dir_; }
    // What the child printed on stderr (for an error message).
    QString errorOutput();

private:
    QProcess process_;
    QString dir_;
    int port_ = 0;
    int chamber_port_ = 0;
    double chamber_time_scale_ = 1;
    std::vector<QString> imu_ports_;
};

// imualign-sim beside the running executable.
QString simExecutablePath();

}  // namespace imualign::station
