# Headless: one DNS record per ready pod, so clients balance per call with
# gRPC's round_robin (ridgeline detect --server dns:///ridgeline:50051); a
# ClusterIP would pin each long-lived HTTP/2 connection to one pod.
apiVersion: v1
kind: Service
metadata:
  name: ridgeline
  labels: {app.kubernetes.io/name: ridgeline}
spec:
  clusterIP: None
  selector: {app.kubernetes.io/name: ridgeline}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc}
    - {name: metrics, port: 9090, targetPort: metrics, appProtocol: http}
