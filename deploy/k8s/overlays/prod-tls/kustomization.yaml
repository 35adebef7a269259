# Production: TLS on the gRPC port and a bearer token on every Detect and
# Match. Expects two Secrets in the namespace, made outside this repository
# (e.g. by cert-manager and a secrets manager):
#   ridgeline-tls    type kubernetes.io/tls (tls.crt, tls.key)
#   ridgeline-token  key `token`: the bearer token
# Clients: ridgeline detect --server dns:///ridgeline.ridgeline:50051 --tls \
#   --ca ca.pem --token-file token ...
namespace: ridgeline
bases:
  - ../../base
patchesStrategicMerge:
  - tls.yaml
