# Ridgeline on Kubernetes (1.24+ for native gRPC probes): the objects every
# environment shares. Render an environment with
#   kubectl kustomize deploy/k8s/overlays/dev       (or prod-tls)
# and apply with `kubectl apply -k deploy/k8s/overlays/prod-tls`.
# deploy/k8s/check-manifests.py checks what the overlays render.
# Selectors are written out in each object (not commonLabels, which would
# also rewrite the NetworkPolicy's client selector).
resources:
  - deployment.yaml
  - service.yaml
  - pdb.yaml
  - hpa.yaml
  - networkpolicy.yaml
images:
  # Pinned: a rollout changes this tag (or sets a digest) on purpose, never
  # by a moving :latest.
  - name: ridgeline
    newTag: "0.1.0"
