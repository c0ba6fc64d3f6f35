# A batch-farm deployment: N replicas, readiness on /readyz (turns 503 while draining),
# liveness on /livez, Prometheus scraping /metrics, graceful SIGTERM drain.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: sketchlift
  labels: { app: sketchlift }
spec:
  replicas: 3
  selector:
    matchLabels: { app: sketchlift }
  template:
    metadata:
      labels: { app: sketchlift }
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8080"
        prometheus.io/path: /metrics
    spec:
      terminationGracePeriodSeconds: 45
      securityContext: { runAsNonRoot: true, runAsUser: 10001 }
      containers:
        - name: sketchlift
          image: sketchlift:latest
          args: ["serve", "--openapi", "/usr/share/sketchlift/openapi.yaml"]
          ports: [{ name: http, containerPort: 8080 }]
          env:
            - { name: SKETCHLIFT_HOST, value: "0.0.0.0" }
            - { name: SKETCHLIFT_PORT, value: "8080" }
            - { name: SKETCHLIFT_MAX_CONCURRENT_SOLVES, value: "2" }
            - { name: SKETCHLIFT_QUEUE_SIZE, value: "16" }
            - name: SKETCHLIFT_API_KEY
              valueFrom: { secretKeyRef: { name: sketchlift, key: api-key, optional: true } }
          resources:
            requests: { cpu: "2", memory: 1Gi }
            limits: { cpu: "2", memory: 4Gi }
          readinessProbe:
            httpGet: { path: /readyz, port: http }
            periodSeconds: 2
            failureThreshold: 1
          livenessProbe:
            httpGet: { path: /livez, port: http }
            periodSeconds: 10
          securityContext:
            readOnlyRootFilesystem: true
            allowPrivilegeEscalation: false
            capabilities: { drop: [ALL] }
---
apiVersion: v1
kind: Service
metadata:
  name: sketchlift
spec:
  selector: { app: sketchlift }
  ports: [{ name: http, port: 80, targetPort: http }]
