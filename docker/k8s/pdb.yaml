# Voluntary disruptions (node drains, upgrades) take one replica at a time; its SIGTERM
# drain finishes the solves it holds while the others take new ones.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: sketchlift
spec:
  maxUnavailable: 1
  selector:
    matchLabels: { app: sketchlift }
