# Scale on CPU: solves are CPU-bound and each replica runs --max-concurrent-solves (2) of
# them on its 2 requested cores, so sustained load above 70% of the request means queued
# solves. Scale-down waits 5 minutes so that a burst's queue is not cut short.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: sketchlift
spec:
  scaleTargetRef: { apiVersion: apps/v1, kind: Deployment, name: sketchlift }
  minReplicas: 2
  maxReplicas: 20
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: { type: Utilization, averageUtilization: 70 }
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
      policies: [{ type: Pods, value: 1, periodSeconds: 60 }]
