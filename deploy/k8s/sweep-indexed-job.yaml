# A hexswarm sweep as a Kubernetes Indexed Job: pod k (0-based completion
# index) runs shard k+1 of N into /sweep/shard-<k+1> on a shared volume; a
# pod that is evicted is retried and resumes (--resume) without redoing runs.
# Set `completions` and `parallelism` and SHARDS to the same N. When the Job
# is complete, merge (e.g. `kubectl apply` a one-off pod, or locally):
#   ground_world sweep-merge --out /sweep/merged /sweep/shard-*
# The image is the one built from deploy/Containerfile (it has ground_world).
apiVersion: batch/v1
kind: Job
metadata:
  name: hexswarm-sweep
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: hexswarm:latest
          env:
            - name: PRESET
              value: paper
            - name: SHARDS
              value: "8"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              i=$((JOB_COMPLETION_INDEX + 1)) &&
              exec ground_world sweep --preset "$PRESET" --shard "$i/$SHARDS"
              --jobs 0 --resume --no-plots --out "/sweep/shard-$i"
          resources:
            requests: {cpu: "4", memory: 2Gi}
            limits: {cpu: "8", memory: 4Gi}
          volumeMounts:
            - name: sweep
              mountPath: /sweep
      volumes:
        - name: sweep
          persistentVolumeClaim:
            claimName: hexswarm-sweep  # ReadWriteMany, shared by all pods
