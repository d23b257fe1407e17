"""An asyncua OPC UA server playing the cell's OPC UA side (third-party peer of the bridge
tests).

    python3 opcua_server.py <port>    (0: any free port)

Endpoint opc.tcp://127.0.0.1:<port>/twin, security None, anonymous. Namespace 2 holds
`ns=2;s=Robot.Rail` (Double, 1.2345, m), `ns=2;s=Robot.Joint1` (Double, degrees: counts
0, 1, ... 89 and again, one step every 50 ms) and the writable command `ns=2;s=Cmd.EStop`
(Boolean). Prints `port=<n>` and `ready` when it serves and `estop=<value>` whenever the command changes.
"""
import asyncio
import sys

from asyncua import Server, ua


async def main():
    port = int(sys.argv[1])
    server = Server()
    await server.init()
    server.set_endpoint(f"opc.tcp://127.0.0.1:{port}/twin")
    server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
    idx = await server.register_namespace("urn:twinmesh:test-cell")
    assert idx == 2, idx
    objects = server.nodes.objects
    robot = await objects.add_object(ua.NodeId("Robot", idx), "Robot")
    await robot.add_variable(ua.NodeId("Robot.Rail", idx), "Rail", 1.2345, ua.VariantType.Double)
    joint1 = await robot.add_variable(ua.NodeId("Robot.Joint1", idx), "Joint1", 0.0, ua.VariantType.Double)
    estop = await robot.add_variable(ua.NodeId("Cmd.EStop", idx), "EStop", False, ua.VariantType.Boolean)
    await estop.set_writable()
    async with server:
        # With port 0 the listener chose the port: the endpoint descriptions (written before
        # the bind) get it too, so clients that follow GetEndpoints connect to it.
        bound = server.bserver._server.sockets[0].getsockname()[1]
        for ep in await server.iserver.get_endpoints():
            ep.EndpointUrl = f"opc.tcp://127.0.0.1:{bound}/twin"
        print(f"port={bound}", flush=True)
        print("ready", flush=True)
        last = None
        k = 0
        while True:
            k += 1
            await joint1.write_value(float(k % 90))
            v = await estop.read_value()
            if v != last:
                print(f"estop={v}", flush=True)
                last = v
            await asyncio.sleep(0.05)


asyncio.run(main())
