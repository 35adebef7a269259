# Voluntary disruptions (node drains, upgrades) keep at least one server.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: ridgeline
  labels: {app.kubernetes.io/name: ridgeline}
spec:
  minAvailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: ridgeline}
