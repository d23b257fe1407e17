"""Third-party clients of the emulated PLC (`edge-agent --plc-listen`): pymodbus and asyncua
read its state and write its command points, decoding the register map and the node ids from
their documentation in deploy/mappings/, not from our code.

    python3 plc_client.py modbus <port> read          # JSON of the decoded registers
    python3 plc_client.py modbus <port> estop 0|1     # write the e-stop command register
    python3 plc_client.py opcua <port> read           # JSON of the Robot.* variables
    python3 plc_client.py opcua <port> estop 0|1      # write Cmd.EStop
"""
import asyncio
import json
import struct
import sys

JOINTS = ["Rail", "Joint1", "Joint2", "Joint3", "Joint4", "Joint5", "Joint6"]


def modbus(port, action, arg):
    from pymodbus.client import ModbusTcpClient

    c = ModbusTcpClient("127.0.0.1", port=port)
    if not c.connect():
        sys.exit(f"cannot connect to 127.0.0.1:{port}")
    if action == "estop":
        r = c.write_register(100, int(arg))
        c.close()
        if r.isError():
            sys.exit(f"write refused: {r}")
        print(json.dumps({"written": int(arg)}))
        return
    r = c.read_holding_registers(0, count=33)
    c.close()
    if r.isError():
        sys.exit(f"read refused: {r}")
    w = r.registers

    def i32(i):
        return struct.unpack(">i", struct.pack(">HH", w[i], w[i + 1]))[0]

    out = {"rail_mm": i32(0) * 0.01}
    for k in range(1, 7):
        out[f"joint{k}_deg"] = i32(2 * k) * 0.001
    out["opening_pct"] = w[20] * 0.1
    out["current_ma"] = w[21] * 0.1
    out["estop"] = w[30]
    out["manual"] = w[31]
    out["moving"] = w[32]
    print(json.dumps(out))


async def opcua(port, action, arg):
    from asyncua import Client, ua

    async with Client(url=f"opc.tcp://127.0.0.1:{port}/") as client:
        ns = await client.get_namespace_index("urn:twinmesh:plc")
        if action == "estop":
            node = client.get_node(f"ns={ns};s=Cmd.EStop")
            await node.write_value(ua.DataValue(ua.Variant(bool(int(arg)), ua.VariantType.Boolean)))
            print(json.dumps({"written": bool(int(arg)), "ns": ns}))
            return
        out = {"ns": ns}
        for name in JOINTS + ["Gripper.OpeningPct", "Gripper.CurrentMa", "EStop", "Manual", "Moving"]:
            out[name] = await client.get_node(f"ns={ns};s=Robot.{name}").read_value()
        # Browse: the variables sit under Objects/Robot.
        robot = await client.nodes.objects.get_child([f"{ns}:Robot"])
        out["browsed"] = len(await robot.get_children())
        print(json.dumps(out))


def main():
    proto, port, action = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    arg = sys.argv[4] if len(sys.argv) > 4 else None
    if proto == "modbus":
        modbus(port, action, arg)
    else:
        asyncio.run(opcua(port, action, arg))


main()
