# Text-line IMUs for coil_table_peer.py (not imualign code): each unit senses
# the peer's own table, g = M * w_unit + bias + white noise, where w_unit is the
# table's rate (plus Earth rate with --latitude) in the fixture frame of the
# mount the test set in holding register 101 (the fixture frame is the unit
# frame: fixture_R_unit is the identity).
#
# Layout, unlike imualign-sim's text lines (gx,gy,gz,ax,ay,az,temp_c in deg/s and g):
#   k,temp_c,sx,sy,sz,fx,fy,fz      one line per sample, "\n"
#   k      the sample counter (0, 1, ...)
#   s*     the gyro in rad/s on the stream's axes: sx = unit z, sy = -(unit x), sz = unit y
#   f*     the specific force in m/s^2 on the same axes
# so a slot reads it with "decoder": "text", "rate_hz": RATE, "gyro_unit": "rad_s",
# "accel_unit": "m_s2", "axes": "-y,z,x",
# "columns": ["skip", "temp_c", "gx", "gy", "gz", "ax", "ay", "az"].
#
# Sample k is the table's state at t0 + k / rate_hz (interpolated from the
# drive's 5 ms physics ticks), not at the time the line is written, so a reader
# that dates line k at k / rate_hz sees the motion when it happened. Lines are
# written in chunks every 5 ms to a non-blocking pty master; what the pty cannot
# take waits, up to 1 s of lines, beyond that the oldest whole lines are dropped
# (counted in stats.json as "lines_unread"; before the station opens a port its
# lines pile up and are dropped this way).
#
# Files in --imu-dir: imuK (a symlink to unit K's pty), truth.json (per unit the
# slot, port, true M, bias, noise), stats.json (per unit the lines generated and
# dropped unread; rewritten every second and at exit).
import bisect
import json
import math
import os
import threading
import time
import tty

import numpy as np

EARTH_RATE_DPS = 15.041067 / 3600.0
G = 9.80665
COLUMNS = ["skip", "temp_c", "gx", "gy", "gz", "ax", "ay", "az"]
AXES = "-y,z,x"
MOUNTS = [None, "+x", "-x", "+y", "-y", "+z", "-z"]  # holding 101: 0 = as started (+z)


def add_arguments(ap):
    ap.add_argument("--imus", type=int, default=0)
    ap.add_argument("--imu-dir", default=".")
    ap.add_argument("--imu-rate-hz", type=float, default=1000.0)
    ap.add_argument("--imu-seed", type=int, default=1)
    ap.add_argument("--imu-noise-dps", type=float, default=0.05)
    ap.add_argument("--latitude", type=float, default=None)


def mount_rotation(up):
    """table_R_fixture: the rotation taking the fixture axis `up` onto table +z
    (the shortest one; half a turn about x for -z)."""
    if up in (None, "+z"):
        return np.eye(3)
    if up == "-z":
        return np.diag([1.0, -1.0, -1.0])
    a = np.zeros(3)
    a["xyz".index(up[1])] = 1.0 if up[0] == "+" else -1.0
    k = np.cross(a, [0.0, 0.0, 1.0])  # unit length: a is horizontal; angle 90 deg
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + K + K @ K


class MotionHistory:
    """The drive's (time, rate, unwrapped position) at each physics tick, last 5 s."""

    def __init__(self):
        self.lock = threading.Lock()
        self.t, self.rate, self.pos = [], [], []

    def add(self, t, rate, position):
        with self.lock:
            if self.pos:
                step = math.fmod(position - math.fmod(self.pos[-1], 360.0) + 540.0, 360.0) - 180.0
                position = self.pos[-1] + step
            self.t.append(t)
            self.rate.append(rate)
            self.pos.append(position)
            cut = bisect.bisect_left(self.t, t - 5.0)
            if cut > 1000:
                del self.t[:cut], self.rate[:cut], self.pos[:cut]

    def at(self, times):
        with self.lock:
            if not self.t:
                return np.zeros(len(times)), np.zeros(len(times))
            return np.interp(times, self.t, self.rate), np.interp(times, self.t, self.pos)


class Unit:
    def __init__(self, slot, seed, noise_dps):
        rng = np.random.default_rng([seed, slot])
        off = np.radians(rng.uniform(-1.0, 1.0, (3, 3)))  # misalignments up to 1 deg
        self.M = np.eye(3) + off - np.diag(np.diag(off)) + np.diag(rng.uniform(-1e-3, 1e-3, 3))  # scale up to 0.1 %
        self.bias = rng.uniform(-0.5, 0.5, 3)
        self.noise = np.random.default_rng([seed, slot, 1])
        self.noise_dps = noise_dps
        self.slot = slot
        self.master = self.slave = -1
        self.port = ""
        self.backlog = bytearray()
        self.generated = 0
        self.unread = 0

    def lines(self, k0, w_unit, f_unit):
        n = len(w_unit)
        g = w_unit @ self.M.T + self.bias + self.noise.standard_normal((n, 3)) * self.noise_dps
        s = np.radians(np.stack([g[:, 2], -g[:, 0], g[:, 1]], axis=1))
        f = np.stack([f_unit[:, 2], -f_unit[:, 0], f_unit[:, 1]], axis=1) * G + self.noise.standard_normal((n, 3)) * 0.002
        out = [f"{k0 + i},25.00,{a:.9f},{b:.9f},{c:.9f},{d:.5f},{e:.5f},{h:.5f}\n"
               for i, (a, b, c, d, e, h) in enumerate(np.hstack([s, f]).tolist())]
        self.generated += n
        return "".join(out).encode()

    def send(self, data, limit):
        self.backlog += data
        try:
            written = os.write(self.master, self.backlog)
        except (BlockingIOError, OSError):
            written = 0
        del self.backlog[:written]
        if len(self.backlog) > limit:
            cut = self.backlog.find(b"\n", len(self.backlog) - limit) + 1
            self.unread += self.backlog.count(b"\n", 0, cut)
            del self.backlog[:cut]


class ImuFarm:
    def __init__(self, args, drive):
        self.drive = drive
        self.rate_hz = args.imu_rate_hz
        self.dir = args.imu_dir
        self.latitude = args.latitude
        self.units = [Unit(k, args.imu_seed, args.imu_noise_dps) for k in range(args.imus)]
        drive.history = MotionHistory()
        self.running = False
        self.thread = None

    def start(self):
        lines = []
        os.makedirs(self.dir, exist_ok=True)
        for u in self.units:
            u.master, u.slave = os.openpty()
            tty.setraw(u.slave)
            os.set_blocking(u.master, False)
            u.port = os.path.join(self.dir, f"imu{u.slot}")
            if os.path.lexists(u.port):
                os.unlink(u.port)
            os.symlink(os.ttyname(u.slave), u.port)
            lines.append(f"imu {u.slot} on {u.port}")
        self.write_truth()
        self.running = True
        self.thread = threading.Thread(target=self.stream, daemon=True)
        self.thread.start()
        return lines

    def stop(self):
        self.running = False
        if self.thread:
            self.thread.join(2.0)
        self.write_stats()

    def write_json(self, name, obj):
        path = os.path.join(self.dir, name)
        with open(path + ".tmp", "w") as f:
            json.dump(obj, f, indent=1)
        os.replace(path + ".tmp", path)

    def write_truth(self):
        self.write_json("truth.json", {
            "rate_hz": self.rate_hz, "latitude_deg": self.latitude,
            "stream": {"gyro_unit": "rad_s", "accel_unit": "m_s2", "axes": AXES, "columns": COLUMNS},
            "model": "g_dps = M_true * w_dps + bias_dps + white noise (w in the unit frame)",
            "units": [{"slot": u.slot, "port": u.port, "M_true": u.M.tolist(), "bias_dps": u.bias.tolist(),
                       "noise_dps": u.noise_dps} for u in self.units]})

    def write_stats(self):
        self.write_json("stats.json", {"units": [{"slot": u.slot, "lines_generated": u.generated, "lines_unread": u.unread}
                                                 for u in self.units]})

    def table_rates(self, times):
        """The table's angular rate in the table frame (deg/s) at each time, (n, 3)."""
        rate, pos = self.drive.history.at(times)
        w = np.zeros((len(times), 3))
        w[:, 2] = rate
        if self.latitude is not None:
            lat, th = math.radians(self.latitude), np.radians(pos)
            north, up = EARTH_RATE_DPS * math.cos(lat), EARTH_RATE_DPS * math.sin(lat)
            w += np.stack([north * np.sin(th), north * np.cos(th), np.full(len(times), up)], axis=1)
        return w

    def stream(self):
        t0 = time.monotonic()
        sent, last_stats = 0, t0
        limit = int(self.rate_hz * 80)  # about 1 s of lines
        while self.running:
            time.sleep(0.005)
            now = time.monotonic()
            due = int((now - t0) * self.rate_hz)
            if due > sent:
                times = t0 + np.arange(sent, due) / self.rate_hz
                R = mount_rotation(MOUNTS[self.drive.mount])
                w_unit = self.table_rates(times) @ R  # rows: R^T w
                f_unit = np.tile(R.T @ [0.0, 0.0, 1.0], (due - sent, 1))
                for u in self.units:
                    u.send(u.lines(sent, w_unit, f_unit), limit)
                sent = due
            if now - last_stats >= 1.0:
                self.write_stats()
                last_stats = now
