# One Ridgeline server on this machine:
#   docker compose -f deploy/compose.yaml up
# Ports are published on loopback only: the server is then plaintext with
# no token, fit for this machine alone. To serve other machines, add TLS and
# a token (deploy/compose.tls.yaml) and set RIDGELINE_BIND=0.0.0.0:
#   RIDGELINE_BIND=0.0.0.0 docker compose -f deploy/compose.yaml \
#     -f deploy/compose.tls.yaml up
services:
  ridgeline:
    build:
      context: ..
      dockerfile: Dockerfile
    image: ridgeline:0.1.0
    ports:
      - "${RIDGELINE_BIND:-127.0.0.1}:50051:50051"  # gRPC
      - "127.0.0.1:9090:9090"                       # Prometheus /metrics
    environment:
      # 2 CPUs -> 2 workers (the cgroup quota); a 3 GiB budget in a 4 GiB
      # limit, caps that fit one largest request (server/CONFIGURATION.md).
      RIDGELINE_MEMORY_BUDGET: 3Gi
      RIDGELINE_MAX_FACES: "6000000"
      RIDGELINE_MAX_VERTICES: "4000000"
    cpus: 2
    mem_limit: 4g
    read_only: true
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    stop_signal: SIGTERM
    # SIGTERM drains: health turns NOT_SERVING, running jobs get
    # --drain_grace (20 s); give them that long before the engine kills it.
    stop_grace_period: 40s
    restart: unless-stopped
