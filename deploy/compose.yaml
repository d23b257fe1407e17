# Twinmesh in containers on one Docker host: a cloud router with twin-core and the registry,
# an edge router with the agents. Each router has its own network; the edge router reaches the
# cloud router over `wan`. Build the image first: docker build -f deploy/Dockerfile -t twinmesh .
# Then: docker compose -f deploy/compose.yaml up; the web HMI is on http://127.0.0.1:8080/.
services:
  router-cloud:
    image: twinmesh
    # The routers' configurations listen on loopback unless told: here, the containers' networks.
    command: ["zenohd", "-c", "/etc/twinmesh/router-cloud.json5", "-l", "tcp/0.0.0.0:7447"]
    # The storage of the twin's learned state (servo models, task progress).
    environment: [ZENOH_BACKEND_FS_ROOT=/var/lib/twinmesh/storage]
    volumes: [storage:/var/lib/twinmesh/storage]
    networks: [cloud, wan]
  twin-core:
    image: twinmesh
    command: ["twin-core", "--zenoh-mode", "client", "--connect", "tcp/router-cloud:7447",
              "--recover", "--record", "/var/lib/twinmesh/recording", "--http", "0.0.0.0:8080"]
    # The HMI leaves loopback here, so it needs its operator's token (16 characters or more):
    # export TWINMESH_HTTP_TOKEN=... before `docker compose up`.
    environment: [TWINMESH_HTTP_TOKEN]
    volumes: [recording:/var/lib/twinmesh/recording]
    ports: ["127.0.0.1:8080:8080"]
    networks: [cloud]
    depends_on: [router-cloud]
  registry:
    image: twinmesh
    command: ["cloud-analytics", "--zenoh-mode", "client", "--connect", "tcp/router-cloud:7447",
              "registry", "--dir", "/var/lib/twinmesh/models"]
    volumes: [models:/var/lib/twinmesh/models]
    networks: [cloud]
    depends_on: [router-cloud]
  router-edge:
    image: twinmesh
    command: ["zenohd", "-c", "/etc/twinmesh/router-edge.json5", "-l", "tcp/0.0.0.0:7447", "-e", "tcp/router-cloud:7447"]
    networks: [edge, wan]
    depends_on: [router-cloud]
  agents:
    image: twinmesh
    command: ["edge-agent", "--zenoh-mode", "client", "--connect", "tcp/router-edge:7447",
              "--kind", "jackal", "--robot", "a", "--count", "5", "--cache-s", "15"]
    networks: [edge]
    depends_on: [router-edge]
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
