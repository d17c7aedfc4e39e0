#include "imualign/devices/sim_imus.h"

#include "imualign/core/units.h"

#include <QJsonArray>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <random>
#include <thread>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace imualign::devices {
namespace {

struct Unit {
    std::unique_ptr<ImuModel> model;
    int master = -1;
    int slave = -1;  // kept open so the pty survives between reader opens
    std::string link;
    SimImuStats stats;
    std::vector<std::uint8_t> backlog;  // generated, not yet taken by the pty
    std::uint64_t bytes_out = 0;        // written to the pty so far
};

QJsonArray matrixJson(const Eigen::Matrix3d &m)
{
    QJsonArray rows;
    for (int i = 0; i < 3; ++i)
        rows.append(QJsonArray{m(i, 0), m(i, 1), m(i, 2)});
    return rows;
}

QJsonArray vectorJson(const Eigen::Vector3d &v) { return QJsonArray{v[0], v[1], v[2]}; }

// Writes what the pty takes without blocking: like a real IMU, the simulator
// never waits for a reader; bytes nobody takes are lost on the wire.
std::size_t writeAvailable(int fd, const std::uint8_t *p, std::size_t n)
{
    std::size_t done = 0;
    while (done < n) {
        const ssize_t w = ::write(fd, p + done, n - done);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            break;  // EAGAIN (nobody reading fast enough) or the pty is gone
        }
        done += std::size_t(w);
    }
    return done;
}

}  // namespace

struct SimImuFarm::Impl {
    SimImuOptions o;
    std::function<TableMotion()> motion;
    std::function<std::vector<double>()> temperatures;  // empty: self-heating
    std::vector<Unit> units;
    mutable std::mutex mutex;  // units' stats and the mount
    Eigen::Matrix3d table_R_fixture = Eigen::Matrix3d::Identity();
    std::thread thread;
    std::atomic<bool> running{false};
    std::mt19937_64 fault_rng;

    // One sample as the unit sends it: the binary frame, or a text line.
    std::vector<std::uint8_t> encodeSample(const ImuModel &model, const FrameFields &fields) const
    {
        if (o.format == SimImuOptions::Format::Binary) {
            const auto f = encodeFrame(fields);
            return {f.begin(), f.end()};
        }
        const FrameScale scale;
        Eigen::Vector3d gyro = o.stream_axes.toStream(model.lastOutputDps()), accel;
        for (int i = 0; i < 3; ++i)
            accel[i] = fields.accel[std::size_t(i)] * scale.accel_lsb_g;
        accel = o.stream_axes.toStream(accel);
        if (o.text_rad_s)
            gyro *= M_PI / 180.0;
        char line[192];
        const int n = std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.6f,%.6f,%.6f,%.2f\n", gyro[0], gyro[1], gyro[2],
                                    accel[0], accel[1], accel[2], fields.temperature_centi_c * 0.01);
        return {line, line + std::max(0, std::min(n, int(sizeof line) - 1))};
    }

    // A byte of the sample flipped (binary: the CRC catches it; text: the line
    // no longer parses).
    void corrupt(std::vector<std::uint8_t> &frame)
    {
        if (o.format == SimImuOptions::Format::Binary)
            frame[10 + fault_rng() % 28] ^= std::uint8_t(1u << (fault_rng() % 8));
        else
            frame[fault_rng() % (frame.size() - 1)] = 'x';
    }

    // Text lines the pty could not take beyond `limit` bytes: the oldest whole
    // lines are lost (the start of a line the pty already has is kept whole).
    static std::uint64_t trimTextBacklog(Unit &u, std::size_t limit)
    {
        if (u.backlog.size() <= limit)
            return 0;
        auto from = std::find(u.backlog.begin(), u.backlog.end(), std::uint8_t('\n'));
        if (from == u.backlog.end())
            return 0;
        ++from;
        auto to = from;
        std::uint64_t lines = 0;
        while (to != u.backlog.end() && std::size_t(u.backlog.end() - to) > limit) {
            to = std::find(to, u.backlog.end(), std::uint8_t('\n'));
            if (to == u.backlog.end())
                break;
            ++to;
            ++lines;
        }
        u.backlog.erase(from, to);
        return lines;
    }

    void stream()
    {
        using clock = std::chrono::steady_clock;
        const auto t0 = clock::now();
        std::uint64_t sent = 0;
        std::uniform_real_distribution<double> u01(0, 1);
        while (running.load()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            const double elapsed = std::chrono::duration<double>(clock::now() - t0).count();
            const auto due = std::uint64_t(elapsed * o.rate_hz);
            if (due <= sent)
                continue;
            const TableMotion m = motion ? motion() : TableMotion{};
            Eigen::Matrix3d mount;
            {
                std::lock_guard lock(mutex);
                mount = table_R_fixture;
            }
            const Eigen::Vector3d w_unit =
                o.geometry ? twoAxisFixtureRateDps(*o.geometry, m.rate_dps, m.position_deg, m.inner_rate_dps, m.inner_position_deg, o.latitude_deg)
                           : fixtureFrameRateDps(m.rate_dps, m.position_deg, mount, o.latitude_deg);
            const double self_heated_c = selfHeatingC(o.temperature_c, o.temperature_rise_c, o.temperature_tau_s, elapsed);
            const std::vector<double> external_c = temperatures ? temperatures() : std::vector<double>{};
            for (int k = 0; k < int(units.size()); ++k) {
                Unit &u = units[k];
                const double temperature_c = std::size_t(k) < external_c.size() ? external_c[std::size_t(k)] : self_heated_c;
                std::vector<std::uint8_t> bytes;
                SimImuStats delta;
                std::uint64_t trailing, leading;
                {
                    std::lock_guard lock(mutex);
                    trailing = u.stats.trailing_faulty;
                    leading = u.stats.leading_faulty;
                }
                for (std::uint64_t f = sent; f < due; ++f) {
                    FrameFields fields = u.model->next(w_unit, temperature_c);
                    if (u.stats.unplugged || u.stats.stopped)
                        continue;
                    if (o.drop_frame_rate > 0 && u01(fault_rng) < o.drop_frame_rate) {
                        ++delta.frames_dropped;
                        ++trailing;
                        continue;
                    }
                    std::vector<std::uint8_t> frame = encodeSample(*u.model, fields);
                    if (o.corrupt_frame_rate > 0 && u01(fault_rng) < o.corrupt_frame_rate) {
                        corrupt(frame);
                        ++delta.frames_corrupted;
                        ++trailing;
                    } else {
                        ++delta.frames_sent;
                        if (u.stats.frames_sent + delta.frames_sent == 1)
                            leading = trailing;  // faulty frames before the first intact one
                        trailing = 0;
                    }
                    bytes.insert(bytes.end(), frame.begin(), frame.end());
                }
                // The device's output buffer (a USB-serial adapter's): what the pty
                // cannot take now waits, up to backlog_s of frames; beyond that the
                // oldest whole frames are lost on the wire (unread, not sent).
                u.backlog.insert(u.backlog.end(), bytes.begin(), bytes.end());
                if (!u.backlog.empty() && u.master >= 0) {
                    const std::size_t written = writeAvailable(u.master, u.backlog.data(), u.backlog.size());
                    u.backlog.erase(u.backlog.begin(), u.backlog.begin() + std::ptrdiff_t(written));
                    u.bytes_out += written;
                }
                const auto limit = std::size_t(std::max(0.0, o.backlog_s) * o.rate_hz) * kFrameBytes;
                if (o.format == SimImuOptions::Format::Text) {
                    delta.frames_unread += trimTextBacklog(u, limit * 2);  // a text line is about twice a frame
                    if (delta.frames_unread)
                        trailing = 0;
                } else if (u.backlog.size() > limit) {
                    // Keep the rest of a frame the pty already has the start of.
                    const std::size_t pos = std::size_t(u.bytes_out % kFrameBytes);
                    const std::size_t keep = std::min(u.backlog.size(), pos ? kFrameBytes - pos : 0);
                    const std::size_t frames = (u.backlog.size() - keep - limit + kFrameBytes - 1) / kFrameBytes;
                    const std::size_t drop = std::min(u.backlog.size() - keep, frames * kFrameBytes);
                    u.backlog.erase(u.backlog.begin() + std::ptrdiff_t(keep), u.backlog.begin() + std::ptrdiff_t(keep + drop));
                    delta.frames_unread += frames;
                    trailing = 0;
                }
                std::lock_guard lock(mutex);
                u.stats.frames_sent += delta.frames_sent;
                u.stats.frames_sent -= std::min(u.stats.frames_sent, delta.frames_unread);  // generated intact, lost on the wire
                u.stats.frames_dropped += delta.frames_dropped;
                u.stats.frames_corrupted += delta.frames_corrupted;
                u.stats.frames_unread += delta.frames_unread;
                u.stats.trailing_faulty = trailing;
                u.stats.leading_faulty = leading;
                if (k == o.stop_unit && elapsed >= o.stop_after_s)
                    u.stats.stopped = true;
                if (k == o.unplug_unit && elapsed >= o.unplug_after_s && !u.stats.unplugged) {
                    u.stats.unplugged = true;
                    ::unlink(u.link.c_str());
                    ::close(u.master);
                    ::close(u.slave);
                    u.master = u.slave = -1;
                }
            }
            sent = due;
        }
    }
};

SimImuFarm::SimImuFarm(SimImuOptions options, std::function<TableMotion()> motion) : d_(std::make_unique<Impl>())
{
    d_->o = std::move(options);
    d_->motion = std::move(motion);
    d_->fault_rng.seed(d_->o.seed ^ 0xFA17ull);
    for (int k = 0; k < d_->o.units; ++k) {
        Unit u;
        SimUnitSpec spec;
        spec.farm_seed = d_->o.seed;
        spec.unit = k;
        spec.max_misalignment_deg = k == d_->o.misalign_unit ? d_->o.misalign_unit_deg : d_->o.max_misalignment_deg;
        spec.max_scale = d_->o.max_scale;
        spec.noise = d_->o.noise;
        spec.max_temp_coeff_dps_per_c = d_->o.max_temp_coeff_dps_per_c;
        spec.max_M_per_c = d_->o.max_M_per_c;
        spec.max_M_per_c2 = d_->o.max_M_per_c2;
        spec.max_bias_per_c_dps = d_->o.max_bias_per_c_dps;
        spec.max_bias_per_c2_dps = d_->o.max_bias_per_c2_dps;
        spec.reference_temperature_c = d_->o.temperature_c;
        spec.rate_hz = d_->o.rate_hz;
        const ImuTruth t = simulatedUnitTruth(spec);
        u.model = std::make_unique<ImuModel>(t);
        d_->units.push_back(std::move(u));
    }
}

SimImuFarm::~SimImuFarm() { stop(); }

Status SimImuFarm::start()
{
    if (d_->o.units < 1 || d_->o.units > 16)
        return DeviceError{DeviceError::Code::Config, "--units must be 1..16", std::to_string(d_->o.units)};
    for (int k = 0; k < int(d_->units.size()); ++k) {
        Unit &u = d_->units[k];
        char name[256] = {};
        termios raw{};
        cfmakeraw(&raw);
        if (::openpty(&u.master, &u.slave, name, &raw, nullptr) != 0)
            return DeviceError{DeviceError::Code::Connection, "cannot create a pty for IMU " + std::to_string(k),
                               std::strerror(errno)};
        ::fcntl(u.master, F_SETFL, ::fcntl(u.master, F_GETFL) | O_NONBLOCK);
        u.link = d_->o.dir + "/imu" + std::to_string(k);
        ::unlink(u.link.c_str());
        if (::symlink(name, u.link.c_str()) != 0)
            return DeviceError{DeviceError::Code::Config, "cannot create the symlink " + u.link, std::strerror(errno)};
    }
    d_->running = true;
    d_->thread = std::thread([this] { d_->stream(); });
    return ok();
}

void SimImuFarm::pause()
{
    if (d_->running.exchange(false) && d_->thread.joinable())
        d_->thread.join();
}

void SimImuFarm::stop()
{
    pause();
    for (Unit &u : d_->units) {
        if (!u.link.empty())
            ::unlink(u.link.c_str());
        if (u.master >= 0)
            ::close(u.master);
        if (u.slave >= 0)
            ::close(u.slave);
        u.master = u.slave = -1;
    }
}

std::vector<std::string> SimImuFarm::portPaths() const
{
    std::vector<std::string> out;
    for (const Unit &u : d_->units)
        out.push_back(u.link);
    return out;
}

void SimImuFarm::setTemperatureSource(std::function<std::vector<double>()> unit_temperatures_c)
{
    d_->temperatures = std::move(unit_temperatures_c);
}

void SimImuFarm::setMount(const Eigen::Matrix3d &table_R_fixture)
{
    std::lock_guard lock(d_->mutex);
    d_->table_R_fixture = table_R_fixture;
}

SimImuStats SimImuFarm::stats(int unit) const
{
    std::lock_guard lock(d_->mutex);
    return d_->units.at(std::size_t(unit)).stats;
}

const ImuTruth &SimImuFarm::truth(int unit) const { return d_->units.at(std::size_t(unit)).model->truth(); }

QJsonObject SimImuFarm::truthJson() const
{
    QJsonArray units;
    for (int k = 0; k < int(d_->units.size()); ++k) {
        const ImuTruth &t = truth(k);
        units.append(QJsonObject{{"slot", k},
                                 {"serial", QStringLiteral("SIM-%1-%2").arg(d_->o.seed).arg(k)},
                                 {"M_true", matrixJson(t.M)},
                                 {"bias_dps", QJsonArray{t.bias_dps[0], t.bias_dps[1], t.bias_dps[2]}},
                                 {"arw_deg_per_rt_h", t.noise.arw_deg_per_rt_h},
                                 {"bias_instability_dph", t.noise.bias_instability_dph},
                                 {"temp_coeff_dps_per_c", QJsonArray{t.noise.temp_coeff_dps_per_c[0], t.noise.temp_coeff_dps_per_c[1],
                                                                     t.noise.temp_coeff_dps_per_c[2]}},
                                 {"reference_temperature_c", t.reference_temperature_c},
                                 {"M_per_c", matrixJson(t.M_per_c)},
                                 {"M_per_c2", matrixJson(t.M_per_c2)},
                                 {"bias_per_c", vectorJson(t.bias_per_c)},
                                 {"bias_per_c2", vectorJson(t.bias_per_c2)},
                                 {"seed", QString::number(t.seed)}});
    }
    return QJsonObject{{"rate_hz", d_->o.rate_hz},
                       {"temperature_c", d_->o.temperature_c},
                       {"temperature_rise_c", d_->o.temperature_rise_c},
                       {"temperature_tau_s", d_->o.temperature_tau_s},
                       {"temperature_source", d_->temperatures ? "external" : "self-heating"},
                       {"latitude_deg", std::isfinite(d_->o.latitude_deg) ? QJsonValue(d_->o.latitude_deg) : QJsonValue()},
                       {"seed", QString::number(d_->o.seed)},
                       {"units", units}};
}

}  // namespace imualign::devices
