# One Ridgeline server on this machine: docker compose -f deploy/compose.yaml up
services:
  ridgeline:
    build:
      context: ..
      dockerfile: Dockerfile
    image: ridgeline:latest
    ports:
      - "50051:50051"
    stop_signal: SIGTERM
    # SIGTERM drains: health turns NOT_SERVING, running jobs get a grace
    # period; give them that long before the engine kills the process.
    stop_grace_period: 40s
    restart: unless-stopped
