#pragma once
// Reads one IMU's stream from a serial port on a worker thread: decodes it,
// counts every drop and corruption, stamps samples with the host's monotonic
// clock and hands them to one consumer in batches through a bounded buffer
// (never a signal per sample). Reports a port that falls silent or vanishes.
//
// Threads: an ImuReader lives on its creator's thread; its QSerialPort and
// decoder live on a private worker thread, reached only by queued calls.
// status() and buffer() are safe from any thread.

#include "imualign/core/imu_frame.h"
#include "imualign/devices/slot_stream.h"

#include <QObject>
#include <QString>

#include <deque>
#include <memory>
#include <functional>
#include <mutex>

class QThread;

namespace imualign::devices {

// Monotonic host clock (ns) that stamps samples; the run engine uses the same.
std::int64_t monotonicNs();

struct ImuPortSettings {
    QString port_path;                 // e.g. /dev/ttyUSB0 or a pty path
    qint32 baud = 921600;
    QString decoder = QStringLiteral("binary");  // "binary" or "text"
    FrameScale scale;                  // binary frames
    TextFormat text;                   // text lines
    AxisMap axes;                      // stream axes -> unit axes, applied to every sample
    // Declared output rate; > 0: the first second of samples measures the
    // stream's rate and is not passed on; a rate off by more than
    // rate_tolerance closes the port with an error naming both rates.
    double rate_hz = 0;
    double rate_tolerance = 0.02;
    int silence_timeout_ms = 500;      // no bytes this long: silent
    std::size_t buffer_capacity = 65536;  // samples held for the consumer (at least one second at rate_hz)
    // Read at raised scheduling priority (SCHED_FIFO, else nice -10) where the
    // system permits; a one-time warning says so where it does not.
    bool raise_priority = true;
};

// A slot's declared stream (the station file) into a reader's settings.
void applySlotStream(const SlotStream &stream, ImuPortSettings &settings);

// Bounded queue of samples between the reader thread and one consumer.
class SampleBuffer {
public:
    explicit SampleBuffer(std::size_t capacity) : capacity_(capacity) {}
    // Appends what fits; the rest is counted in overflowed(), never silently lost.
    void push(std::vector<ImuSample> &batch);
    // Moves out everything held, oldest first.
    std::vector<ImuSample> take();
    std::size_t size() const;
    std::uint64_t overflowed() const;
    // While draining (an operator prompt), pushed samples are counted in
    // drained() and dropped instead of held: a prompt of any length never
    // fills the buffer, and nothing from it reaches the next window.
    // `tap`, when given, still sees each dropped batch (a live display keeps
    // moving while the run waits); it is called on the pushing thread.
    void setDraining(bool on, std::function<void(const std::vector<ImuSample> &)> tap = {});
    std::uint64_t drained() const;

private:
    mutable std::mutex mutex_;
    std::vector<ImuSample> held_;
    std::size_t capacity_;
    std::uint64_t overflowed_ = 0;
    std::uint64_t drained_ = 0;
    bool draining_ = false;
    std::function<void(const std::vector<ImuSample> &)> drain_tap_;
};

struct ReaderStatus {
    DecodeCounters counters;
    std::uint64_t overflowed = 0;
    std::uint64_t drained = 0;         // dropped while draining (prompts)
    std::uint64_t rate_check_samples = 0;  // used to measure the rate at start, not passed on
    double measured_rate_hz = 0;       // once the rate check has decided (0 before, or without one)
    bool open = false;
    bool silent = false;
    bool vanished = false;
    QString error;
};

class PortWorker;

class ImuReader : public QObject {
    Q_OBJECT
public:
    explicit ImuReader(const ImuPortSettings &settings, QObject *parent = nullptr);
    ~ImuReader() override;  // closes the port and joins the worker thread

    // Opens the port on the worker; emits opened() or failed().
    void start();
    void stop();

    SampleBuffer &buffer() { return *buffer_; }
    ReaderStatus status() const;
    const ImuPortSettings &settings() const { return settings_; }

signals:
    void opened();
    void failed(const QString &error);   // could not open; names the port
    void silent(int quiet_ms);           // once per silence
    void resumed();
    void vanished(const QString &error); // the port went away (unplugged, the peer closed)
    void samplesAvailable();             // at most about every 20 ms while data flows

private:
    ImuPortSettings settings_;
    std::shared_ptr<SampleBuffer> buffer_;
    QThread *thread_ = nullptr;
    PortWorker *worker_ = nullptr;
};

}  // namespace imualign::devices
