"""A pymodbus TCP server playing a PLC (third-party peer of the Modbus bridge tests).

    python3 modbus_plc.py <port>      (0: any free port; prints `port=<n>` once it serves)

Each of the four tables has 256 entries, all zero except:
- holding registers 0-1: 1234.5 as a big-endian f32 (ABCD; a rail position in mm);
- input registers 0-1: 45.0 as a little-endian f32 (DCBA: low word first, bytes swapped in
  each; a joint angle in degrees);
- discrete input 3: on (manual mode).
Coils and the other registers are left for the bridge to write.
pymodbus 3.16's sequential data blocks start at address 1 for register 0.
"""
import asyncio
import struct
import sys

from pymodbus.datastore import ModbusDeviceContext, ModbusSequentialDataBlock, ModbusServerContext
from pymodbus.server import ModbusTcpServer

port = int(sys.argv[1])
holding = [0] * 256
holding[0], holding[1] = struct.unpack(">HH", struct.pack(">f", 1234.5))
inputs = [0] * 256
# Little-endian bytes D C B A, read as two registers of two bytes each (Modbus sends a
# register high byte first).
inputs[0], inputs[1] = struct.unpack(">HH", struct.pack("<f", 45.0))
discrete = [False] * 256
discrete[3] = True
ctx = ModbusServerContext(
    devices=ModbusDeviceContext(
        hr=ModbusSequentialDataBlock(1, holding),
        ir=ModbusSequentialDataBlock(1, inputs),
        di=ModbusSequentialDataBlock(1, discrete),
        co=ModbusSequentialDataBlock(1, [False] * 256),
    ),
    single=True,
)


async def main():
    server = ModbusTcpServer(context=ctx, address=("127.0.0.1", port))
    serving = asyncio.create_task(server.serve_forever())
    # The listener's own port (pymodbus binds before serve_forever's first await returns).
    while server.transport is None:
        await asyncio.sleep(0.01)
    print(f"port={server.transport.sockets[0].getsockname()[1]}", flush=True)
    await serving


asyncio.run(main())
