"""An asyncua OPC UA server playing the cell's OPC UA side (third-party peer of the bridge
tests).

    python3 opcua_server.py <port> [--secure <cert.der> <key.pem> <user>:<password>]
    (port 0: any free port)

Endpoint opc.tcp://127.0.0.1:<port>/twin, security None, anonymous; with --secure only
Basic256Sha256 SignAndEncrypt with that certificate and only that user (anonymous refused). Namespace 2 holds
`ns=2;s=Robot.Rail` (Double, 1.2345, m), `ns=2;s=Robot.Joint1` (Double, degrees: counts
0, 1, ... 89 and again, one step every 50 ms) and the writable command `ns=2;s=Cmd.EStop`
(Boolean). Prints `port=<n>` and `ready` when it serves and `estop=<value>` whenever the command changes.
"""
import asyncio
import sys

from asyncua import Server, ua
from asyncua.server.user_managers import UserManager
from asyncua.crypto.permission_rules import User, UserRole


class OneUser(UserManager):
    """Accepts one user name and password, nobody else."""

    def __init__(self, name, password):
        self.name, self.password = name, password

    def get_user(self, iserver, username=None, password=None, certificate=None):
        if username == self.name and password == self.password:
            return User(role=UserRole.User)
        return None


async def main():
    port = int(sys.argv[1])
    secure = sys.argv[sys.argv.index("--secure") + 1:][:3] if "--secure" in sys.argv else None
    if secure:
        name, password = secure[2].split(":", 1)
        server = Server(user_manager=OneUser(name, password))
    else:
        server = Server()
    await server.init()
    server.set_endpoint(f"opc.tcp://127.0.0.1:{port}/twin")
    if secure:
        await server.load_certificate(secure[0])
        await server.load_private_key(secure[1])
        server.set_security_policy([ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt])
        server.set_identity_tokens([ua.UserNameIdentityToken])
    else:
        server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
    idx = await server.register_namespace("urn:twinmesh:test-cell")
    assert idx == 2, idx
    if secure:
        # The server's application URI is its certificate's.
        await server.set_application_uri("urn:twinmesh:test-cell")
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
