# sketchlift as N replicas behind a Service: readiness on /readyz (503 while draining),
# liveness on /livez, both on the probe port (its own threads, so slow or busy client
# connections never fail a probe), Prometheus scraping /metrics there too, graceful SIGTERM
# drain. Memory is sized from a measured peak (docs/design/server.md, "Kubernetes").
# With hpa.yaml, pdb.yaml and service.yaml: kubectl apply -f docker/k8s/
apiVersion: apps/v1
kind: Deployment
metadata:
  name: sketchlift
  labels: { app: sketchlift }
spec:
  replicas: 3
  selector:
    matchLabels: { app: sketchlift }
  strategy:
    type: RollingUpdate
    rollingUpdate: { maxUnavailable: 0, maxSurge: 1 }
  template:
    metadata:
      labels: { app: sketchlift }
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8081"
        prometheus.io/path: /metrics
    spec:
      # > --drain-grace (20 s) + the longest solve allowed to finish after it.
      terminationGracePeriodSeconds: 45
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        seccompProfile: { type: RuntimeDefault }
      containers:
        - name: sketchlift
          image: sketchlift:latest
          args: ["serve", "--openapi", "/usr/share/sketchlift/openapi.yaml"]
          ports:
            - { name: http, containerPort: 8080 }
            - { name: probes, containerPort: 8081 }
          env:
            - { name: SKETCHLIFT_HOST, value: "0.0.0.0" }
            - { name: SKETCHLIFT_PORT, value: "8080" }
            - { name: SKETCHLIFT_PROBE_PORT, value: "8081" }
            - { name: SKETCHLIFT_MAX_CONCURRENT_SOLVES, value: "2" }
            - { name: SKETCHLIFT_QUEUE_SIZE, value: "16" }
            - { name: SKETCHLIFT_DRAIN_GRACE, value: "20" }
            - name: SKETCHLIFT_API_KEY
              valueFrom: { secretKeyRef: { name: sketchlift, key: api-key, optional: true } }
          resources:
            requests: { cpu: "2", memory: 1536Mi }
            limits: { cpu: "2", memory: 3Gi }
          readinessProbe:
            httpGet: { path: /readyz, port: probes }
            periodSeconds: 2
            timeoutSeconds: 1
            failureThreshold: 1
          livenessProbe:
            httpGet: { path: /livez, port: probes }
            periodSeconds: 10
            timeoutSeconds: 2
            failureThreshold: 3
          securityContext:
            readOnlyRootFilesystem: true
            allowPrivilegeEscalation: false
            capabilities: { drop: [ALL] }
