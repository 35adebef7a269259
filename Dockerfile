# Ridgeline server image.
#   docker build -t ridgeline .
#   docker run --rm -p 127.0.0.1:50051:50051 ridgeline
# Configuration is by RIDGELINE_* environment variables (every server flag;
# server/CONFIGURATION.md) or by flags after the image name.
# Build stage: the same install script and build as CI.
FROM debian:bookworm AS build
WORKDIR /src
COPY deploy/install-deps.sh deploy/install-deps.sh
RUN bash deploy/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release \
      -DRIDGELINE_BUILD_TESTS=OFF -DRIDGELINE_BUILD_BENCHMARKS=OFF \
 && cmake --build /build -j2 --target ridgeline-server ridgeline \
 && strip /build/server/ridgeline-server /build/server/ridgeline-draco-decoder \
          /build/client/ridgeline

# Runtime stage: Debian slim with only the shared libraries the binaries use
# (no -dev package; deploy/image-ci-test.sh checks).
FROM debian:bookworm-slim
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libgrpc++1.51 libgrpc29 libprotobuf32 libabsl20220623 libopenmesh1 \
      libdraco7 libprometheus-cpp-core1.0 libprometheus-cpp-pull1.0 \
      libcairo2 fonts-dejavu-core ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --no-create-home ridgeline
COPY --from=build /build/server/ridgeline-server /usr/local/bin/ridgeline-server
# Every upload is decoded in this child (server/isolated_decode.h); the
# server finds it next to its own executable.
COPY --from=build /build/server/ridgeline-draco-decoder /usr/local/bin/ridgeline-draco-decoder
COPY --from=build /build/client/ridgeline /usr/local/bin/ridgeline
USER 10001
# gRPC on 50051 (TLS once RIDGELINE_TLS_CERT/KEY are set), plaintext
# health-only on 50052 (probes and the HEALTHCHECK, TLS or not), Prometheus
# /metrics on 9090.
ENV RIDGELINE_ADDRESS=0.0.0.0 RIDGELINE_PORT=50051 \
    RIDGELINE_HEALTH_PORT=50052 RIDGELINE_METRICS_PORT=9090
EXPOSE 50051 50052 9090
HEALTHCHECK --interval=15s --timeout=5s --start-period=5s --retries=3 \
  CMD ["/usr/local/bin/ridgeline", "health", "--server", "127.0.0.1:50052"]
ENTRYPOINT ["/usr/local/bin/ridgeline-server"]
