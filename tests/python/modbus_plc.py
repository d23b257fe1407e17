"""A pymodbus TCP server playing a PLC (third-party peer of the Modbus bridge tests).

    python3 modbus_plc.py <port>

Holding registers 0..255, all zero except registers 0-1: 1234.5 as a big-endian f32 (a rail
position in mm). pymodbus 3.16's sequential data blocks start at address 1 for register 0.
"""
import asyncio
import struct
import sys

from pymodbus.datastore import ModbusDeviceContext, ModbusSequentialDataBlock, ModbusServerContext
from pymodbus.server import StartAsyncTcpServer

port = int(sys.argv[1])
hi, lo = struct.unpack(">HH", struct.pack(">f", 1234.5))
values = [0] * 256
values[0], values[1] = hi, lo
block = ModbusSequentialDataBlock(1, values)
ctx = ModbusServerContext(devices=ModbusDeviceContext(hr=block), single=True)
asyncio.run(StartAsyncTcpServer(context=ctx, address=("127.0.0.1", port)))
