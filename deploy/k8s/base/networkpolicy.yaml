# Who may talk to the servers: pods labelled ridgeline-client=true in this
# namespace on the gRPC port, Prometheus (a namespace named monitoring) on
# the metrics port. Kubelet's probes come from the node and are not
# subject to this policy. The server opens no connection: no egress.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: ridgeline
  labels: {app.kubernetes.io/name: ridgeline}
spec:
  podSelector:
    matchLabels: {app.kubernetes.io/name: ridgeline}
  policyTypes: [Ingress, Egress]
  ingress:
    - from:
        - podSelector:
            matchLabels: {ridgeline-client: "true"}
      ports:
        - {port: 50051, protocol: TCP}
    - from:
        - namespaceSelector:
            matchLabels: {kubernetes.io/metadata.name: monitoring}
      ports:
        - {port: 9090, protocol: TCP}
  egress: []
