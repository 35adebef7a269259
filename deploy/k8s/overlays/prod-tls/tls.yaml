apiVersion: apps/v1
kind: Deployment
metadata:
  name: ridgeline
spec:
  replicas: 3
  template:
    spec:
      containers:
        - name: ridgeline
          env:
            - {name: RIDGELINE_TLS_CERT, value: /etc/ridgeline/tls/tls.crt}
            - {name: RIDGELINE_TLS_KEY, value: /etc/ridgeline/tls/tls.key}
            - {name: RIDGELINE_TOKEN_FILE, value: /etc/ridgeline/token/token}
          volumeMounts:
            - {name: tls, mountPath: /etc/ridgeline/tls, readOnly: true}
            - {name: token, mountPath: /etc/ridgeline/token, readOnly: true}
      volumes:
        - name: tls
          secret: {secretName: ridgeline-tls, defaultMode: 0440}
        - name: token
          secret: {secretName: ridgeline-token, defaultMode: 0440}
      securityContext:
        # Secret files readable by the server's group.
        fsGroup: 10001
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: ridgeline
spec:
  minReplicas: 3
  maxReplicas: 20
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: ridgeline
spec:
  minAvailable: 2
