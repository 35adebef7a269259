# Ridgeline on Kubernetes (1.24+ for native gRPC probes).
# kubectl apply -f deploy/k8s/ridgeline.yaml
# Clients reach every replica with: ridgeline detect --server dns:///ridgeline-headless:50051
# (a headless Service gives one DNS record per pod; the client spreads
# requests with gRPC's round_robin policy).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ridgeline
  labels: {app: ridgeline}
spec:
  replicas: 2
  selector:
    matchLabels: {app: ridgeline}
  template:
    metadata:
      labels: {app: ridgeline}
    spec:
      terminationGracePeriodSeconds: 40
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: ridgeline
          image: ridgeline:latest
          imagePullPolicy: IfNotPresent
          args: ["--address", "0.0.0.0", "--port", "50051"]
          ports:
            - {name: grpc, containerPort: 50051}
          readinessProbe:
            grpc: {port: 50051}
            periodSeconds: 5
          livenessProbe:
            grpc: {port: 50051}
            periodSeconds: 15
            failureThreshold: 4
          resources:
            # Detection holds ~400 bytes per triangle at peak; 2 GiB covers
            # a few concurrent million-triangle meshes.
            requests: {cpu: "2", memory: 1Gi}
            limits: {memory: 2Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: ridgeline-headless
spec:
  clusterIP: None
  selector: {app: ridgeline}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc}
