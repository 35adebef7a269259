# Sizing, kept consistent with the server's own budget (server/CONFIGURATION.md):
#   cpu 2 (request = limit): --workers follows the cgroup quota -> 2 workers.
#   memory limit 4Gi; --memory_budget 3Gi for admitted requests (uploads +
#   ~400 B per face detected + 100 B per vertex); the rest is gRPC, the
#   allocator's slack and the process. --max_faces 6M and --max_vertices 4M
#   at --max_upload_bytes 256Mi fit one largest request in the budget
#   (6M x 400 + 4M x 100 + 256Mi = 3.07 GB < 3Gi), so the largest request
#   accepted is refused only while others hold the memory, never OOM-killed.
# Shutdown: preStop sleeps 5 s (endpoints stop sending first), then SIGTERM
# drains for --drain_grace 20 s, then up to 3 s for stopped work:
# terminationGracePeriodSeconds 40 >= 5 + 20 + 3.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ridgeline
  labels: {app.kubernetes.io/name: ridgeline}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: ridgeline}
  revisionHistoryLimit: 5
  strategy:
    rollingUpdate: {maxSurge: 1, maxUnavailable: 0}
  template:
    metadata:
      labels: {app.kubernetes.io/name: ridgeline}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9090"
        prometheus.io/path: /metrics
    spec:
      automountServiceAccountToken: false
      terminationGracePeriodSeconds: 40
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels: {app.kubernetes.io/name: ridgeline}
      containers:
        - name: ridgeline
          image: ridgeline
          imagePullPolicy: IfNotPresent
          env:
            - {name: RIDGELINE_ADDRESS, value: "0.0.0.0"}
            - {name: RIDGELINE_PORT, value: "50051"}
            - {name: RIDGELINE_HEALTH_PORT, value: "50052"}
            - {name: RIDGELINE_METRICS_PORT, value: "9090"}
            - {name: RIDGELINE_QUEUE_LENGTH, value: "4"}
            - {name: RIDGELINE_MEMORY_BUDGET, value: "3Gi"}
            - {name: RIDGELINE_MAX_UPLOAD_BYTES, value: "268435456"}
            - {name: RIDGELINE_MAX_FACES, value: "6000000"}
            - {name: RIDGELINE_MAX_VERTICES, value: "4000000"}
            - {name: RIDGELINE_DRAIN_GRACE, value: "20s"}
          ports:
            - {name: grpc, containerPort: 50051}
            - {name: health, containerPort: 50052}
            - {name: metrics, containerPort: 9090}
          # The health port is plaintext even when 50051 is TLS: kubelet's
          # gRPC probes cannot speak TLS.
          startupProbe:
            grpc: {port: 50052, service: ridgeline.v1.FeatureService}
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            grpc: {port: 50052, service: ridgeline.v1.FeatureService}
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc: {port: 50052}
            periodSeconds: 15
            timeoutSeconds: 5
            failureThreshold: 4
          lifecycle:
            preStop:
              exec:
                command: ["/bin/sleep", "5"]
          resources:
            requests: {cpu: "2", memory: 4Gi, ephemeral-storage: 64Mi}
            limits: {cpu: "2", memory: 4Gi, ephemeral-storage: 256Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            privileged: false
            capabilities:
              drop: [ALL]
            seccompProfile: {type: RuntimeDefault}
          volumeMounts:
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: tmp
          emptyDir: {sizeLimit: 64Mi}
