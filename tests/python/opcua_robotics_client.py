"""An integrator's OPC UA client (asyncua) of twin-core's OPC UA Robotics server.

Connects at Basic256Sha256 SignAndEncrypt with a client certificate and (optionally) a user,
then, for each robot given:

  browse     walks from the Objects folder by the specification's browse names
             (DI:DeviceSet / <robot> / Robotics:MotionDevices / <device> / Robotics:Axes / ...)
             and prints one JSON document: every node's type definition, the axes with their
             MotionProfile, EngineeringUnits and values, the power trains, the controller and
             the safety state.
  subscribe  subscribes (published every 100 ms, sampled every 10 ms) to every axis's ActualPosition and to the safety state's
             EmergencyStop and ProtectiveStop for --seconds, then prints every data change as a
             JSON line {"robot", "node", "value", "t": when it arrived}.

A refused connection prints {"refused": "<status or error>"} and exits 3.
"""

import argparse
import asyncio
import json
import sys
import time

from asyncua import Client, ua
from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

DI = "http://opcfoundation.org/UA/DI/"
ROBOTICS = "http://opcfoundation.org/UA/Robotics/"
TWINMESH = "urn:twinmesh:twin"


class Tree:
    def __init__(self, client, ns):
        self.client = client
        self.di, self.rob, self.tw = ns

    async def child(self, node, ns, name):
        return await node.get_child([ua.QualifiedName(name, ns).to_string()])

    async def type_of(self, node):
        t = await node.read_type_definition()
        return (await self.client.get_node(t).read_browse_name()).Name

    async def value(self, node):
        try:
            return await node.read_value()
        except ua.UaStatusCodeError as e:
            return {"status": type(e).__name__}

    async def params(self, node):
        """The children of a node's DI:ParameterSet: name -> value (and unit)."""
        ps = await self.child(node, self.di, "ParameterSet")
        out = {}
        for v in await ps.get_children():
            name = (await v.read_browse_name())
            entry = {"ns": name.NamespaceIndex, "value": await self.value(v)}
            try:
                eu = await (await self.child(v, 0, "EngineeringUnits")).read_value()
                entry["unit"] = {"id": eu.UnitId, "name": eu.DisplayName.Text}
            except ua.UaError:
                pass
            out[name.Name] = entry
        return out

    async def folder(self, node, name):
        return await (await self.child(node, self.rob, name)).get_children()

    async def robot(self, robot):
        objects = self.client.nodes.objects
        system = await self.child(await self.child(objects, self.di, "DeviceSet"), self.tw, robot)
        doc = {"robot": robot, "type": await self.type_of(system), "devices": []}
        for device in await self.folder(system, "MotionDevices"):
            d = {
                "name": (await device.read_browse_name()).Name,
                "type": await self.type_of(device),
                "params": await self.params(device),
                "axes": [],
                "power_trains": [],
            }
            for prop in ("Manufacturer", "Model", "SerialNumber"):
                v = await (await self.child(device, self.di, prop)).read_value()
                d[prop] = v.Text if isinstance(v, ua.LocalizedText) else v
            d["category"] = await (await self.child(device, self.rob, "MotionDeviceCategory")).read_value()
            for axis in await self.folder(device, "Axes"):
                d["axes"].append({
                    "name": (await axis.read_browse_name()).Name,
                    "type": await self.type_of(axis),
                    "profile": await (await self.child(axis, self.rob, "MotionProfile")).read_value(),
                    "params": await self.params(axis),
                })
            for train in await self.folder(device, "PowerTrains"):
                motor = await self.child(train, self.tw, "Motor")
                d["power_trains"].append({
                    "name": (await train.read_browse_name()).Name,
                    "type": await self.type_of(train),
                    "motor_type": await self.type_of(motor),
                    "motor": await self.params(motor),
                })
            try:
                extra = await self.folder(device, "AdditionalComponents")
                d["components"] = [
                    {"name": (await c.read_browse_name()).Name, "type": await self.type_of(c),
                     "params": await self.params(c)}
                    for c in extra
                ]
            except ua.UaError:
                d["components"] = []
            doc["devices"].append(d)
        controllers = []
        for c in await self.folder(system, "Controllers"):
            software = []
            for s in await self.folder(c, "Software"):
                rev = await (await self.child(s, self.di, "SoftwareRevision")).read_value()
                software.append({"name": (await s.read_browse_name()).Name, "type": await self.type_of(s), "revision": rev})
            tasks = []
            for t in await self.folder(c, "TaskControls"):
                tasks.append({"type": await self.type_of(t), "params": await self.params(t)})
            controllers.append({
                "type": await self.type_of(c),
                "params": await self.params(c),
                "software": software,
                "tasks": tasks,
            })
        doc["controllers"] = controllers
        states = []
        for s in await self.folder(system, "SafetyStates"):
            estops = await self.folder(s, "EmergencyStopFunctions")
            pstops = await self.folder(s, "ProtectiveStopFunctions")
            states.append({
                "type": await self.type_of(s),
                "params": await self.params(s),
                "estop_functions": [await self.type_of(f) for f in estops],
                "pstop_functions": [await self.type_of(f) for f in pstops],
            })
        doc["safety"] = states
        return doc


class Changes:
    """Every data change, kept until the subscription ends (printing from the callback would
    slow the client's publish loop)."""

    def __init__(self, names):
        self.names = names
        self.seen = []

    def datachange_notification(self, node, val, data):
        robot, name = self.names[node.nodeid.to_string()]
        self.seen.append({"robot": robot, "node": name, "value": val, "t": time.time()})


async def main():
    p = argparse.ArgumentParser()
    p.add_argument("url")
    p.add_argument("mode", choices=["browse", "subscribe"])
    p.add_argument("--cert", required=True)
    p.add_argument("--key", required=True)
    p.add_argument("--server-cert", required=True)
    p.add_argument("--uri", default="urn:twinmesh:test-client")
    p.add_argument("--user")
    p.add_argument("--password")
    p.add_argument("--robot", action="append", default=[])
    p.add_argument("--seconds", type=float, default=10.0)
    p.add_argument("--insecure", action="store_true", help="security None (the server has no such endpoint)")
    a = p.parse_args()

    client = Client(a.url, timeout=10)
    client.application_uri = a.uri
    if not a.insecure:
        await client.set_security(
            SecurityPolicyBasic256Sha256,
            a.cert,
            a.key,
            server_certificate=a.server_cert,
            mode=ua.MessageSecurityMode.SignAndEncrypt,
        )
    if a.user:
        client.set_user(a.user)
        client.set_password(a.password)
    try:
        await client.connect()
    except Exception as e:  # the refusal, as the stack reports it
        print(json.dumps({"refused": f"{type(e).__name__}: {e}"}), flush=True)
        sys.exit(3)
    try:
        ns = [await client.get_namespace_index(u) for u in (DI, ROBOTICS, TWINMESH)]
        tree = Tree(client, ns)
        if a.mode == "browse":
            print(json.dumps({"namespaces": ns, "robots": [await tree.robot(r) for r in a.robot]}), flush=True)
            return
        names, nodes = {}, []
        for robot in a.robot:
            system = await tree.child(await tree.child(client.nodes.objects, tree.di, "DeviceSet"), tree.tw, robot)
            for device in await tree.folder(system, "MotionDevices"):
                for axis in await tree.folder(device, "Axes"):
                    ps = await tree.child(axis, tree.di, "ParameterSet")
                    n = await tree.child(ps, tree.rob, "ActualPosition")
                    names[n.nodeid.to_string()] = (robot, (await axis.read_browse_name()).Name)
                    nodes.append(n)
            for s in await tree.folder(system, "SafetyStates"):
                ps = await tree.child(s, tree.di, "ParameterSet")
                for v in ("EmergencyStop", "ProtectiveStop"):
                    n = await tree.child(ps, tree.rob, v)
                    names[n.nodeid.to_string()] = (robot, v)
                    nodes.append(n)
        changes = Changes(names)
        sub = await client.create_subscription(100, changes)
        # Sampled every 10 ms (the server's floor; asyncua's default is 50 ms): every
        # mirrored sample of the 50 Hz telemetry.
        await sub.subscribe_data_change(nodes, queuesize=100, sampling_interval=10)
        print(json.dumps({"subscribed": len(nodes)}), flush=True)
        await asyncio.sleep(a.seconds)
        await sub.delete()
        for c in changes.seen:
            print(json.dumps(c))
    finally:
        await client.disconnect()


if __name__ == "__main__":
    asyncio.run(main())
