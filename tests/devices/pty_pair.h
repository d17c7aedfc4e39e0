#pragma once
// An in-process pseudo-terminal pair for serial tests: the device under test
// opens slavePath(); the test plays the IMU on the master side.

#include <QString>

#include <cerrno>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <span>

namespace imualign::test {

class PtyPair {
public:
    PtyPair()
    {
        char name[256] = {};
        termios raw{};
        cfmakeraw(&raw);
        if (::openpty(&master_, &slave_, name, &raw, nullptr) == 0)
            path_ = QString::fromLocal8Bit(name);
    }
    ~PtyPair()
    {
        closeMaster();
        if (slave_ >= 0)
            ::close(slave_);
    }
    bool ok() const { return !path_.isEmpty(); }
    QString slavePath() const { return path_; }
    // Writes everything, waiting (with a deadline) while the pty buffer is full.
    bool write(std::span<const std::uint8_t> bytes, int timeout_ms = 10000)
    {
        std::size_t done = 0;
        while (done < bytes.size()) {
            pollfd p{master_, POLLOUT, 0};
            if (::poll(&p, 1, timeout_ms) <= 0)
                return false;
            const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
            if (n < 0 && errno != EAGAIN && errno != EINTR)
                return false;
            if (n > 0)
                done += std::size_t(n);
        }
        return true;
    }
    // The IMU side hangs up (a cable pulled, the simulator gone).
    void closeMaster()
    {
        if (master_ >= 0)
            ::close(master_);
        master_ = -1;
    }
    // The test keeps its own slave fd open so the pty survives until the reader opens it.
    void closeSlave()
    {
        if (slave_ >= 0)
            ::close(slave_);
        slave_ = -1;
    }

private:
    int master_ = -1;
    int slave_ = -1;
    QString path_;
};

}  // namespace imualign::test
