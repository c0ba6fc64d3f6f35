# A batch farm: an indexed Job whose pods each quad-mesh one shard of the inputs in
# /data/in into /data/out. `sketchlift quadrangulate` takes its shard (--shard i/n) from
# JOB_COMPLETION_INDEX and JOB_COMPLETIONS, which Kubernetes sets in indexed Jobs; the
# shards together cover every input once. A pod exits 1 when an input of its shard failed
# (its log names each one), and that index alone is retried (backoffLimitPerIndex needs
# Kubernetes 1.29+; on older clusters drop it and backoffLimit counts for the whole Job).
apiVersion: batch/v1
kind: Job
metadata:
  name: sketchlift-quadrangulate
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 4
  backoffLimitPerIndex: 1
  maxFailedIndexes: 8
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels: { app: sketchlift-batch }
    spec:
      restartPolicy: Never
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        seccompProfile: { type: RuntimeDefault }
      containers:
        - name: quadrangulate
          image: sketchlift:latest
          args: ["quadrangulate", "/data/in", "-o", "/data/out", "--format", "glb"]
          env:
            # Kubernetes sets JOB_COMPLETION_INDEX itself; the shard count is the Job's.
            - { name: JOB_COMPLETIONS, value: "8" }
          resources:
            # The CLI solves one input at a time.
            requests: { cpu: "1", memory: 1536Mi }
            limits: { cpu: "1", memory: 2Gi }
          volumeMounts:
            - { name: data, mountPath: /data }
          securityContext:
            readOnlyRootFilesystem: true
            allowPrivilegeEscalation: false
            capabilities: { drop: [ALL] }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: sketchlift-batch }
