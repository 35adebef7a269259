# 1 CPU -> 1 worker; memory limit 2Gi with a 1536Mi budget: --max_faces 2.5M
# and --max_vertices 1.5M at --max_upload_bytes 128Mi fit one request
# (2.5M x 400 + 1.5M x 100 + 128Mi = 1.28 GB < 1536Mi).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ridgeline
spec:
  replicas: 1
  template:
    spec:
      containers:
        - name: ridgeline
          env:
            - {name: RIDGELINE_MEMORY_BUDGET, value: "1536Mi"}
            - {name: RIDGELINE_MAX_UPLOAD_BYTES, value: "134217728"}
            - {name: RIDGELINE_MAX_FACES, value: "2500000"}
            - {name: RIDGELINE_MAX_VERTICES, value: "1500000"}
            - {name: RIDGELINE_LOG_LEVEL, value: "debug"}
          resources:
            requests: {cpu: "1", memory: 2Gi}
            limits: {cpu: "1", memory: 2Gi}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: ridgeline
spec:
  minReplicas: 1
  maxReplicas: 2
---
# One replica: a PDB of minAvailable 1 would block every node drain.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: ridgeline
spec:
  minAvailable: null
  maxUnavailable: 1
