# A developer's cluster (kind, minikube): one small replica, plaintext, no
# token; the base's security context and probes unchanged.
namespace: ridgeline-dev
bases:
  - ../../base
patchesStrategicMerge:
  - small.yaml
