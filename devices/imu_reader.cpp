#include "imualign/devices/imu_reader.h"

#include <QFileInfo>
#include <QSerialPort>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>

#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

namespace imualign::devices {

std::int64_t monotonicNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void SampleBuffer::push(std::vector<ImuSample> &batch)
{
    std::lock_guard lock(mutex_);
    if (draining_) {
        drained_ += batch.size();
        if (drain_tap_)
            drain_tap_(batch);
        batch.clear();
        return;
    }
    const std::size_t room = capacity_ > held_.size() ? capacity_ - held_.size() : 0;
    const std::size_t n = std::min(room, batch.size());
    held_.insert(held_.end(), batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(n));
    overflowed_ += batch.size() - n;
    batch.clear();
}

std::vector<ImuSample> SampleBuffer::take()
{
    std::lock_guard lock(mutex_);
    std::vector<ImuSample> out;
    out.swap(held_);
    held_.reserve(out.capacity());
    return out;
}

std::size_t SampleBuffer::size() const
{
    std::lock_guard lock(mutex_);
    return held_.size();
}

std::uint64_t SampleBuffer::overflowed() const
{
    std::lock_guard lock(mutex_);
    return overflowed_;
}

void SampleBuffer::setDraining(bool on, std::function<void(const std::vector<ImuSample> &)> tap)
{
    std::lock_guard lock(mutex_);
    draining_ = on;
    drain_tap_ = on ? std::move(tap) : nullptr;
}

std::uint64_t SampleBuffer::drained() const
{
    std::lock_guard lock(mutex_);
    return drained_;
}

void applySlotStream(const SlotStream &stream, ImuPortSettings &s)
{
    s.decoder = stream.decoder;
    s.scale = stream.scale;
    s.text = stream.text;
    s.axes = stream.axes;
    s.rate_hz = stream.rate_hz;
    if (stream.rate_hz > 0)
        s.buffer_capacity = std::max(s.buffer_capacity, std::size_t(std::ceil(stream.rate_hz)));
}

namespace {

// SCHED_FIFO (a modest 20 of 99), else nice -10, for the calling thread; the
// first refusal in the process is reported once.
void raiseThreadPriority()
{
    sched_param sp{};
    sp.sched_priority = 20;
    const int fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (fifo == 0)
        return;
    if (::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), -10) == 0)
        return;
    static std::atomic<bool> noted{false};
    if (!noted.exchange(true))
        qWarning("imualign: the IMU readers run at normal scheduling priority (SCHED_FIFO and nice -10 were refused: %s); "
                 "on a loaded station PC grant CAP_SYS_NICE or an rtprio limit (docs/imu-streams.md)",
                 std::strerror(fifo));
}

}  // namespace

// Owns the port and the decoder; lives on the reader's worker thread.
class PortWorker : public QObject {
    Q_OBJECT
public:
    PortWorker(const ImuPortSettings &s, std::shared_ptr<SampleBuffer> buffer) : settings_(s), buffer_(std::move(buffer))
    {
        if (s.decoder == QLatin1String("text"))
            decoder_ = std::make_unique<TextLineDecoder>(s.text);
        else
            decoder_ = std::make_unique<BinaryFrameDecoder>(s.scale);
        if (s.rate_hz > 0)
            rate_check_ = std::make_unique<StreamRateCheck>(s.rate_hz, s.decoder != QLatin1String("text"), 1.0, s.rate_tolerance);
    }

    ReaderStatus status() const
    {
        std::lock_guard lock(status_mutex_);
        ReaderStatus st = status_;
        st.overflowed = buffer_->overflowed();
        st.drained = buffer_->drained();
        return st;
    }

public slots:
    void open()
    {
        if (settings_.raise_priority)
            raiseThreadPriority();
        port_ = new QSerialPort(this);
        port_->setPortName(settings_.port_path);
        if (!port_->open(QIODevice::ReadOnly)) {
            const QString e = QStringLiteral("cannot open IMU port '%1': %2").arg(settings_.port_path, port_->errorString());
            setError(e);
            emit failed(e);
            return;
        }
        // Line settings may be refused on a pty (a kernel pty refuses parity, 7 data bits, RTS and DTR); the port stays usable.
        port_->setBaudRate(settings_.baud);
        port_->setDataBits(QSerialPort::Data8);
        port_->setParity(QSerialPort::NoParity);
        port_->setStopBits(QSerialPort::OneStop);
        port_->setFlowControl(QSerialPort::NoFlowControl);
        port_->clearError();
        connect(port_, &QSerialPort::readyRead, this, &PortWorker::onReadyRead);
        connect(port_, &QSerialPort::errorOccurred, this, &PortWorker::onError);
        last_rx_ns_ = monotonicNs();
        watchdog_ = new QTimer(this);
        watchdog_->setInterval(50);
        connect(watchdog_, &QTimer::timeout, this, &PortWorker::onWatchdog);
        watchdog_->start();
        {
            std::lock_guard lock(status_mutex_);
            status_.open = true;
        }
        emit opened();
    }

    void close()
    {
        if (watchdog_)
            watchdog_->stop();
        if (port_) {
            port_->disconnect(this);
            port_->close();
        }
        std::lock_guard lock(status_mutex_);
        status_.open = false;
    }

signals:
    void opened();
    void failed(const QString &error);
    void silent(int quiet_ms);
    void resumed();
    void vanished(const QString &error);
    void samplesAvailable();

private slots:
    void onReadyRead()
    {
        const QByteArray bytes = port_->readAll();
        if (bytes.isEmpty())
            return;
        const std::int64_t now = monotonicNs();
        last_rx_ns_ = now;
        decoder_->feed(std::span(reinterpret_cast<const std::uint8_t *>(bytes.constData()), std::size_t(bytes.size())), now,
                       batch_);
        applyAxisMap(settings_.axes, batch_);
        if (!checkRate(now))
            return;
        bool was_silent = false;
        {
            std::lock_guard lock(status_mutex_);
            status_.counters = decoder_->counters();
            was_silent = status_.silent;
            status_.silent = false;
        }
        if (was_silent)
            emit resumed();
        if (!batch_.empty()) {
            buffer_->push(batch_);
            if (now - last_notify_ns_ > 20'000'000) {
                last_notify_ns_ = now;
                emit samplesAvailable();
            }
        }
    }

    void onError(QSerialPort::SerialPortError e)
    {
        if (e == QSerialPort::NoError)
            return;
        // Line-setting refusals on a pty are not fatal; losing the device is.
        if (e == QSerialPort::ResourceError || e == QSerialPort::DeviceNotFoundError || e == QSerialPort::PermissionError)
            reportVanished(port_->errorString());
    }

    // The declared rate against the measured one, while it is being measured:
    // those samples are not passed on. false: the port was closed (a mismatch).
    bool checkRate(std::int64_t now)
    {
        if (!rate_check_ || rate_check_->state() == StreamRateCheck::State::Ok)
            return true;
        const StreamRateCheck::State st = rate_check_->add(batch_, now);
        std::lock_guard lock(status_mutex_);
        if (st == StreamRateCheck::State::Measuring) {
            status_.rate_check_samples += batch_.size();
            batch_.clear();
            return true;
        }
        status_.measured_rate_hz = rate_check_->measuredHz();
        if (st == StreamRateCheck::State::Ok)
            return true;
        const double off = 100.0 * (rate_check_->measuredHz() / settings_.rate_hz - 1.0);
        const QString e = QStringLiteral("IMU port '%1': the stream runs at %2 Hz, the station file declares rate_hz %3 Hz "
                                         "(%4 %, more than %5 %): fix rate_hz or the IMU's output rate")
                              .arg(settings_.port_path)
                              .arg(rate_check_->measuredHz(), 0, 'f', 1)
                              .arg(settings_.rate_hz, 0, 'g', 10)
                              .arg(off, 0, 'f', 1)
                              .arg(100.0 * settings_.rate_tolerance, 0, 'g', 3);
        status_.error = e;
        batch_.clear();
        QMetaObject::invokeMethod(this, [this, e] { close(); emit failed(e); }, Qt::QueuedConnection);
        return false;
    }

    void reportVanished(const QString &why)
    {
        const QString msg = QStringLiteral("IMU port '%1' vanished: %2").arg(settings_.port_path, why);
        bool first = false;
        {
            std::lock_guard lock(status_mutex_);
            first = !status_.vanished;
            status_.vanished = true;
            status_.error = msg;
        }
        close();
        if (first)
            emit vanished(msg);
    }

    void onWatchdog()
    {
        // QSerialPort does not report every way a port goes away: a USB adapter
        // pulled removes the device node, a pty whose other end closed shows
        // POLLHUP. Check both every tick.
        if (port_ && port_->isOpen()) {
            if (!QFileInfo::exists(settings_.port_path)) {
                reportVanished(QStringLiteral("the device node is gone"));
                return;
            }
            pollfd p{static_cast<int>(port_->handle()), POLLIN, 0};
            if (::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL))) {
                reportVanished(QStringLiteral("the other end hung up"));
                return;
            }
        }
        const std::int64_t quiet_ns = monotonicNs() - last_rx_ns_;
        if (quiet_ns < std::int64_t(settings_.silence_timeout_ms) * 1'000'000)
            return;
        bool first = false;
        {
            std::lock_guard lock(status_mutex_);
            first = !status_.silent;
            status_.silent = true;
        }
        if (first)
            emit silent(int(quiet_ns / 1'000'000));
    }

private:
    void setError(const QString &e)
    {
        std::lock_guard lock(status_mutex_);
        status_.error = e;
    }

    ImuPortSettings settings_;
    std::shared_ptr<SampleBuffer> buffer_;
    std::unique_ptr<FrameDecoder> decoder_;
    std::unique_ptr<StreamRateCheck> rate_check_;
    QSerialPort *port_ = nullptr;
    QTimer *watchdog_ = nullptr;
    std::vector<ImuSample> batch_;
    std::int64_t last_rx_ns_ = 0;
    std::int64_t last_notify_ns_ = 0;
    mutable std::mutex status_mutex_;
    ReaderStatus status_;
};

ImuReader::ImuReader(const ImuPortSettings &settings, QObject *parent)
    : QObject(parent), settings_(settings), buffer_(std::make_shared<SampleBuffer>(settings.buffer_capacity))
{
    thread_ = new QThread(this);
    thread_->setObjectName(QStringLiteral("imu-reader"));
    worker_ = new PortWorker(settings_, buffer_);
    worker_->moveToThread(thread_);
    connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &PortWorker::opened, this, &ImuReader::opened);
    connect(worker_, &PortWorker::failed, this, &ImuReader::failed);
    connect(worker_, &PortWorker::silent, this, &ImuReader::silent);
    connect(worker_, &PortWorker::resumed, this, &ImuReader::resumed);
    connect(worker_, &PortWorker::vanished, this, &ImuReader::vanished);
    connect(worker_, &PortWorker::samplesAvailable, this, &ImuReader::samplesAvailable);
    thread_->start();
}

ImuReader::~ImuReader()
{
    stop();
    thread_->quit();
    thread_->wait();
}

void ImuReader::start() { QMetaObject::invokeMethod(worker_, &PortWorker::open, Qt::QueuedConnection); }

void ImuReader::stop()
{
    if (thread_->isRunning())
        QMetaObject::invokeMethod(worker_, &PortWorker::close, Qt::BlockingQueuedConnection);
}

ReaderStatus ImuReader::status() const { return worker_->status(); }

}  // namespace imualign::devices

#include "imu_reader.moc"
