# The replicas' solve port inside the cluster. The probe port stays off the Service: only
# the kubelet and Prometheus (by pod address) talk to it.
apiVersion: v1
kind: Service
metadata:
  name: sketchlift
  labels: { app: sketchlift }
spec:
  selector: { app: sketchlift }
  ports:
    - { name: http, port: 80, targetPort: http }
