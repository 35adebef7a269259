# Detection is CPU-bound with one worker per CPU: CPU utilisation is the
# load signal. Scale-down waits 5 minutes so a batch's lull does not drain
# pods mid-batch.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: ridgeline
  labels: {app.kubernetes.io/name: ridgeline}
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: ridgeline
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
