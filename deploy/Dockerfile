# One image with every Twinmesh binary and zenohd 1.10.2; the compose file picks the role.
# Build from the repository root: docker build -f deploy/Dockerfile -t twinmesh .
FROM rust:1.95-bookworm AS build
RUN apt-get update && apt-get install -y --no-install-recommends libclang-dev && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
# zenohd and, for the cloud router's storage of the twin's learned state, its storage manager
# and filesystem backend (deploy/zenoh-plugins.sh builds them for this zenohd).
RUN cargo build --release --workspace --bins \
 && cargo install zenohd --version 1.10.2 --locked --root /out \
 && ZENOH_PLUGINS_DIR=/out/lib deploy/zenoh-plugins.sh \
 && cp target/release/edge-agent target/release/twin-core target/release/cloud-analytics target/release/twinctl /out/bin/

FROM debian:bookworm-slim
# The font the experiments' PNG plots are drawn with.
RUN apt-get update && apt-get install -y --no-install-recommends fonts-dejavu-core && rm -rf /var/lib/apt/lists/*
COPY --from=build /out/bin/ /usr/local/bin/
COPY --from=build /out/lib/ /usr/local/lib/
COPY deploy/zenoh/ /etc/twinmesh/
# The routers' start script: zenohd with the arguments of a file, one per line (compose.yaml).
COPY deploy/systemd/twinmesh-router /usr/local/bin/
COPY data/models/ /var/lib/twinmesh/models/
# Every role runs as `twinmesh`, not root; what it keeps lives in volumes: the models, the
# recordings, the router's storage of the twin's learned state, and the certificates.
# uid 10001: deploy/secure.py compose gives each service's keys to it.
RUN useradd --system --uid 10001 --user-group --home-dir /var/lib/twinmesh twinmesh \
 && mkdir -p /var/lib/twinmesh/recording /var/lib/twinmesh/storage /etc/twinmesh/certs \
 && chown -R twinmesh /var/lib/twinmesh
USER twinmesh
VOLUME ["/var/lib/twinmesh/models", "/var/lib/twinmesh/recording", "/var/lib/twinmesh/storage", "/etc/twinmesh/certs"]
WORKDIR /var/lib/twinmesh
