# An independent Modbus client (pymodbus) for the tests: reads and writes the
# simulator's registers by the register map's own description, decoding with
# pymodbus' BinaryPayloadDecoder, never with imualign code.
# argv[1]: JSON {transport, host, port | path, map, [unit (default 1)], read: [functions], write: [[function, value]]}
# Prints JSON {function: {"value": v, "raw": [registers]}}.
import json
import sys

from pymodbus.client import ModbusSerialClient, ModbusTcpClient
from pymodbus.constants import Endian
from pymodbus.payload import BinaryPayloadBuilder, BinaryPayloadDecoder

cfg = json.loads(sys.argv[1])
regmap = json.load(open(cfg["map"]))["functions"]
UNIT = cfg.get("unit", 1)
E = {"big": Endian.Big, "little": Endian.Little}
WIDE = ("u32", "i32", "f32")

if cfg["transport"] == "tcp":
    client = ModbusTcpClient(cfg["host"], port=cfg["port"], timeout=2)
else:
    client = ModbusSerialClient(port=cfg["path"], baudrate=115200, timeout=2)
if not client.connect():
    sys.exit("peer: cannot connect")


def check(r, what):
    if r.isError():
        sys.exit(f"peer: {what}: {r}")
    return r


def read(name):
    s = regmap[name]
    t = s.get("type", "bool")
    if s["kind"] in ("coil", "discrete"):
        f = client.read_coils if s["kind"] == "coil" else client.read_discrete_inputs
        r = check(f(s["address"], 1, slave=UNIT), name)
        return {"value": bool(r.bits[0]), "raw": [int(r.bits[0])]}
    n = 2 if t in WIDE else 1
    f = client.read_holding_registers if s["kind"] == "holding" else client.read_input_registers
    r = check(f(s["address"], n, slave=UNIT), name)
    d = BinaryPayloadDecoder.fromRegisters(r.registers, byteorder=E[s.get("byte_order", "big")],
                                           wordorder=E[s.get("word_order", "big")])
    v = {"u16": d.decode_16bit_uint, "i16": d.decode_16bit_int, "u32": d.decode_32bit_uint,
         "i32": d.decode_32bit_int, "f32": d.decode_32bit_float}[t]()
    return {"value": v * s.get("scale", 1), "raw": list(r.registers)}


def write(name, value):
    s = regmap[name]
    t = s.get("type", "bool")
    if s["kind"] == "coil":
        check(client.write_coil(s["address"], bool(value), slave=UNIT), name)
        return
    b = BinaryPayloadBuilder(byteorder=E[s.get("byte_order", "big")], wordorder=E[s.get("word_order", "big")])
    raw = value / s.get("scale", 1)
    {"u16": b.add_16bit_uint, "i16": b.add_16bit_int, "u32": b.add_32bit_uint,
     "i32": b.add_32bit_int, "f32": b.add_32bit_float}[t](raw if t == "f32" else int(round(raw)))
    check(client.write_registers(s["address"], b.to_registers(), slave=UNIT), name)


for name, value in cfg.get("write", []):
    write(name, value)
print(json.dumps({name: read(name) for name in cfg.get("read", [])}))
client.close()
