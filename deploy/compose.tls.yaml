# TLS on the gRPC port and a bearer token on every Detect and Match, on top
# of deploy/compose.yaml. Put the files in deploy/secrets/ first, e.g.
#   mkdir -p deploy/secrets && cd deploy/secrets
#   openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes \
#     -keyout tls.key -out tls.crt -days 365 -subj /CN=ridgeline.example \
#     -addext subjectAltName=DNS:ridgeline.example
#   head -c 32 /dev/urandom | base64 > token
#   chmod 0644 tls.key token   # read by the image's uid 10001
# Clients: ridgeline detect --server ridgeline.example:50051 --tls \
#   --ca deploy/secrets/tls.crt --token-file deploy/secrets/token mesh.stl
# The image's HEALTHCHECK uses the plaintext health-only port (50052, not
# published), so it keeps working with TLS on.
services:
  ridgeline:
    environment:
      RIDGELINE_TLS_CERT: /run/secrets/tls.crt
      RIDGELINE_TLS_KEY: /run/secrets/tls.key
      RIDGELINE_TOKEN_FILE: /run/secrets/token
    secrets: [tls.crt, tls.key, token]
secrets:
  tls.crt: {file: ./secrets/tls.crt}
  tls.key: {file: ./secrets/tls.key}
  token: {file: ./secrets/token}
