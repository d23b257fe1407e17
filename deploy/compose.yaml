# Twinmesh in containers on one Docker host, secured like the systemd install: a cloud router
# with twin-core and the registry, an edge router (site `a`) with the agents; every link
# mutual TLS, both routers with the default-deny access control and the 4 MiB size limit of
# deploy/secure.py. Each router has its own network; the edge router reaches the cloud router
# over `wan`. The service names are the routers' DNS names, which their certificates carry.
#
#   docker build -f deploy/Dockerfile -t twinmesh .
#   python3 deploy/secure.py compose          # deploy/compose.secure/: keys and configs
#   export TWINMESH_HTTP_TOKEN=...            # the HMI's operator token (16+ characters)
#   docker compose -f deploy/compose.yaml up
#   docker compose -f deploy/compose.yaml run --rm twinctl robots
#
# The web HMI is on http://127.0.0.1:8080/ (published on the Docker host's loopback only).
# Each service mounts only its own directory of deploy/compose.secure at /etc/twinmesh/certs:
# the CA, its own key and certificate, and its router.args or client.json5.
x-twinmesh: &twinmesh
  image: twinmesh
  restart: unless-stopped
services:
  router-cloud:
    <<: *twinmesh
    command: ["twinmesh-router"]
    environment:
      - ROUTER_CONFIG=/etc/twinmesh/router-cloud.json5
      - ROUTER_ARGS=/etc/twinmesh/certs/router.args
      # The storage of the twin's learned state (servo models, task progress).
      - ZENOH_BACKEND_FS_ROOT=/var/lib/twinmesh/storage
    volumes:
      - storage:/var/lib/twinmesh/storage
      - ./compose.secure/router-cloud:/etc/twinmesh/certs:ro
    networks: [cloud, wan]
  twin-core:
    <<: *twinmesh
    command: ["twin-core", "--zenoh-config", "/etc/twinmesh/certs/client.json5",
              "--recover", "--record", "/var/lib/twinmesh/recording", "--http", "0.0.0.0:8080"]
    # The HMI leaves the container's loopback, so it needs its operator's token.
    environment: [TWINMESH_HTTP_TOKEN]
    volumes:
      - recording:/var/lib/twinmesh/recording
      - ./compose.secure/twin-core:/etc/twinmesh/certs:ro
    ports: ["127.0.0.1:8080:8080"]
    networks: [cloud]
    depends_on: [router-cloud]
  registry:
    <<: *twinmesh
    command: ["cloud-analytics", "--zenoh-config", "/etc/twinmesh/certs/client.json5",
              "registry", "--dir", "/var/lib/twinmesh/models"]
    volumes:
      - models:/var/lib/twinmesh/models
      - ./compose.secure/registry:/etc/twinmesh/certs:ro
    networks: [cloud]
    depends_on: [router-cloud]
  router-edge-a:
    <<: *twinmesh
    command: ["twinmesh-router"]
    environment:
      - ROUTER_CONFIG=/etc/twinmesh/router-edge.json5
      - ROUTER_ARGS=/etc/twinmesh/certs/router.args
    volumes:
      - ./compose.secure/router-edge-a:/etc/twinmesh/certs:ro
    networks: [edge, wan]
    depends_on: [router-cloud]
  agents:
    <<: *twinmesh
    command: ["edge-agent", "--zenoh-config", "/etc/twinmesh/certs/client.json5",
              "--kind", "jackal", "--robot", "a", "--count", "5", "--cache-s", "15"]
    volumes:
      - ./compose.secure/agents:/etc/twinmesh/certs:ro
    networks: [edge]
    depends_on: [router-edge-a]
  # The operator's CLI, on demand: docker compose run --rm twinctl <command>.
  twinctl:
    <<: *twinmesh
    restart: "no"
    profiles: [tools]
    entrypoint: ["twinctl", "--zenoh-config", "/etc/twinmesh/certs/client.json5"]
    command: ["robots"]
    volumes:
      - ./compose.secure/twinctl:/etc/twinmesh/certs:ro
    networks: [cloud]
    depends_on: [router-cloud]
  # The maintenance identity's CLI: the one that may command robots directly
  # (docker compose run --rm twinctl-maintenance estop a-1 --direct: an e-stop with the twin
  # down). Operators command through the twin (the twinctl service above).
  twinctl-maintenance:
    <<: *twinmesh
    restart: "no"
    profiles: [tools]
    entrypoint: ["twinctl", "--zenoh-config", "/etc/twinmesh/certs/client.json5"]
    command: ["robots"]
    volumes:
      - ./compose.secure/twinctl-maintenance:/etc/twinmesh/certs:ro
    networks: [cloud]
    depends_on: [router-cloud]
# What outlives the containers: the registry's models (seeded from the image), the
# recordings, the learned-state storage.
volumes:
  models: {}
  recording: {}
  storage: {}
networks:
  cloud: {}
  edge: {}
  wan: {}
