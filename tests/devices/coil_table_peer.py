# An independent rate-table controller for the tests, written with pymodbus
# (not imualign code), with a register layout unlike imualign-sim's. What it
# is (resources/maps/coil-table-example.json describes it for the station):
#
#   unit id 7 (other unit ids get no answer), Modbus TCP on 127.0.0.1
#   coils    0 servo enable (level: 1 = enable; the drive reports it enabled only
#              --enable-delay-ms later)
#            1 stop (push button: ramps to 0 and holds until a new set point or an enable)
#            2 e-stop reset, 3 fault reset (push buttons)
#   holding  0-1 rate set point, f32, low word first (CDAB), deg/s
#            2-3 acceleration limit, u32, 0.01 deg/s^2 per count, high word first
#            10  heartbeat (any write feeds the watchdog)
#            100 test input: 1 = e-stop button pressed, 0 = released (not in the map)
#            101 test input: how the operator mounted the fixture (the IMUs sense the
#                table about it): 0 = as started (+z up), 1..6 = +x, -x, +y, -y, +z, -z up
#            102 test input: any write clears the peak rate (input 8-9)
#   input    0-1 measured rate, i32, 0.001 deg/s per count, low word first
#            2-3 position, u32, 0.001 deg per count, high word first, [0, 360)
#            4   status: bit 0 enabled, bit 3 fault, bit 5 e-stop
#            5   fault code: 2 = watchdog (heartbeat missing while the set point or the rate is non-zero)
#            (test outputs, not in the map:)
#            6   how many times the drive became enabled
#            7   how many of those enables had a non-zero set point to resume (stale set point)
#            8-9 peak |measured rate| since start or the last write of holding 102,
#                u32, 0.001 deg/s per count, low word first
#            10  the mount in effect (as holding 101)
#
# Like many velocity-mode drives it has no command register: while enabled it
# follows its rate set point, and it KEEPS that set point across a stop and a
# disable; a fresh enable resumes it. The state is updated every 5 ms.
# No model id, no firmware register, no position set point, no in-motion or
# at-rate bits, no e-stop command.
#
# With --imus N it also streams N text-line IMUs (coil_table_imus.py: one pty
# per unit, lines at --imu-rate-hz, rad/s, axes and columns unlike imualign-sim's)
# that sense THIS table's rotation about the mount of holding 101, and writes
# their truth (true M, bias) to DIR/truth.json.
#
# argv: --port N (0: any free port), --enable-delay-ms MS (400), --watchdog-ms MS (500),
#       --imus N (0), --imu-dir DIR, --imu-rate-hz HZ (1000), --imu-seed S (1),
#       --imu-noise-dps SIGMA (0.05, white, per sample), --latitude DEG (none: no Earth rate)
# Prints "listening on 127.0.0.1:PORT" once it accepts connections, then
# "imu K on DIR/imuK" per unit; stops on SIGTERM/SIGINT.
import argparse
import asyncio
import math
import signal
import struct
import sys
import time

import coil_table_imus
from pymodbus.datastore import ModbusSequentialDataBlock, ModbusServerContext, ModbusSlaveContext
from pymodbus.server.async_io import ModbusTcpServer

UNIT = 7
TICK_S = 0.005
ESTOP_DECEL = 2000.0


class Drive:
    def __init__(self, enable_delay_s, watchdog_s):
        self.enable_delay_s = enable_delay_s
        self.watchdog_s = watchdog_s
        self.enabled = False
        self.enable_at = None
        self.stopped = False
        self.setpoint = 0.0
        self.accel = 100.0
        self.rate = 0.0
        self.position = 0.0
        self.fault_code = 0
        self.estop_latched = False
        self.estop_pressed = False
        self.last_heartbeat = time.monotonic()
        self.enables = 0
        self.stale_enables = 0
        self.peak_rate = 0.0
        self.mount = 0
        self.history = None  # coil_table_imus.MotionHistory when IMUs stream

    # Writes from the station (coils / holding registers).
    def on_coil(self, address, value):
        if address == 0:
            if value and not self.enabled and self.fault_code == 0 and not self.estop_latched:
                if self.enable_at is None:
                    self.enable_at = time.monotonic() + self.enable_delay_s
            elif not value:
                self.enabled = False
                self.enable_at = None
        elif address == 1 and value:
            self.stopped = True
        elif address == 2 and value and not self.estop_pressed:
            self.estop_latched = False
        elif address == 3 and value and not self.estop_latched:
            self.fault_code = 0

    def on_holding(self, regs):
        self.setpoint = struct.unpack(">f", struct.pack(">HH", regs[1], regs[0]))[0]
        self.accel = max(((regs[2] << 16) | regs[3]) * 0.01, 1e-3)
        self.stopped = False  # a new set point is followed

    def heartbeat(self):
        self.last_heartbeat = time.monotonic()

    def step(self, now, dt):
        if self.enable_at is not None and now >= self.enable_at:
            self.enable_at = None
            if self.fault_code == 0 and not self.estop_latched:
                self.enabled = True
                self.stopped = False  # resumes the set point it kept
                self.enables += 1
                self.stale_enables += 1 if self.setpoint != 0 else 0
                self.last_heartbeat = now
        if self.estop_pressed:
            self.estop_latched = True
        moving = self.enabled and ((not self.stopped and self.setpoint != 0) or self.rate != 0)
        if moving and self.watchdog_s > 0 and now - self.last_heartbeat > self.watchdog_s:
            self.fault_code = 2
        if self.fault_code or self.estop_latched:
            self.enabled = False
            self.enable_at = None
        following = self.enabled and not self.stopped
        target = self.setpoint if following else 0.0
        limit = self.accel if (self.enabled or self.fault_code == 0 and not self.estop_latched) else ESTOP_DECEL
        delta = target - self.rate
        self.rate += max(-limit * dt, min(limit * dt, delta))
        self.position = math.fmod(self.position + self.rate * dt, 360.0)
        if self.position < 0:
            self.position += 360.0
        self.peak_rate = max(self.peak_rate, abs(self.rate))
        if self.history is not None:
            self.history.add(now, self.rate, self.position)

    def inputs(self):
        raw_rate = int(round(self.rate / 0.001)) & 0xFFFFFFFF
        raw_pos = int(round(self.position / 0.001)) % 360000
        status = (1 if self.enabled else 0) | (8 if self.fault_code else 0) | (32 if self.estop_latched else 0)
        peak = min(int(round(self.peak_rate / 0.001)), 0xFFFFFFFF)
        return [raw_rate & 0xFFFF, raw_rate >> 16, raw_pos >> 16, raw_pos & 0xFFFF, status, self.fault_code,
                min(self.enables, 0xFFFF), min(self.stale_enables, 0xFFFF), peak & 0xFFFF, peak >> 16, self.mount]


class Slave(ModbusSlaveContext):
    """Applies the station's writes to the drive as they arrive."""

    def __init__(self, drive, **kwargs):
        super().__init__(**kwargs)
        self.drive = drive

    def setValues(self, fc_as_hex, address, values):
        super().setValues(fc_as_hex, address, values)
        if fc_as_hex in (5, 15):
            for k, v in enumerate(values):
                self.drive.on_coil(address + k, bool(v))
                if address + k in (1, 2, 3):
                    super().setValues(5, address + k, [False])  # push buttons read 0 again
        elif fc_as_hex in (6, 16):
            end = address + len(values)
            if address < 4 and end > 0:
                self.drive.on_holding(self.getValues(3, 0, 4))
            if address <= 10 < end:
                self.drive.heartbeat()
            if address <= 100 < end:
                self.drive.estop_pressed = bool(self.getValues(3, 100, 1)[0])
            if address <= 101 < end:
                code = self.getValues(3, 101, 1)[0]
                self.drive.mount = code if 0 <= code <= 6 else self.drive.mount
            if address <= 102 < end:
                self.drive.peak_rate = abs(self.drive.rate)


async def physics(drive, slave):
    last = time.monotonic()
    while True:
        await asyncio.sleep(TICK_S)
        now = time.monotonic()
        drive.step(now, now - last)
        last = now
        ModbusSlaveContext.setValues(slave, 4, 0, drive.inputs())
        ModbusSlaveContext.setValues(slave, 5, 0, [drive.enabled])  # the enable coil shows the state


async def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--port", type=int, default=0)
    ap.add_argument("--enable-delay-ms", type=float, default=400)
    ap.add_argument("--watchdog-ms", type=float, default=500)
    coil_table_imus.add_arguments(ap)
    args = ap.parse_args()
    drive = Drive(args.enable_delay_ms / 1000.0, args.watchdog_ms / 1000.0)
    imus = coil_table_imus.ImuFarm(args, drive) if args.imus > 0 else None
    slave = Slave(drive, co=ModbusSequentialDataBlock(0, [False] * 8), di=ModbusSequentialDataBlock(0, [False] * 8),
                  hr=ModbusSequentialDataBlock(0, [0] * 128), ir=ModbusSequentialDataBlock(0, drive.inputs() + [0] * 16),
                  zero_mode=True)
    context = ModbusServerContext(slaves={UNIT: slave}, single=False)
    server = ModbusTcpServer(context, address=("127.0.0.1", args.port), ignore_missing_slaves=True)
    serve = asyncio.ensure_future(server.serve_forever())
    await server.serving
    print(f"listening on 127.0.0.1:{server.server.sockets[0].getsockname()[1]}", flush=True)
    tick = asyncio.ensure_future(physics(drive, slave))
    if imus:
        for line in imus.start():
            print(line, flush=True)
    stop = asyncio.get_running_loop().create_future()
    for sig in (signal.SIGTERM, signal.SIGINT):
        asyncio.get_running_loop().add_signal_handler(sig, lambda: stop.done() or stop.set_result(True))
    await stop
    if imus:
        imus.stop()
    tick.cancel()
    await server.shutdown()
    serve.cancel()


if __name__ == "__main__":
    asyncio.run(main())
    sys.exit(0)
