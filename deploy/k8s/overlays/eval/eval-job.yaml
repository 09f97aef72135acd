# N workers split one benchmark deterministically: worker i runs `--shard i/N`.
# When all completions succeed, merge the shards from any pod that mounts the volume:
#   grapheqa eval merge /results     # joins episodes.shard-*-of-4.jsonl into episodes.jsonl
#   grapheqa eval report /results
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: eval-results
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 5Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: grapheqa-eval
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 2
  maxFailedIndexes: 4
  template:
    metadata:
      labels:
        app.kubernetes.io/name: grapheqa
        app.kubernetes.io/component: eval
    spec:
      restartPolicy: Never
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: eval
          image: grapheqa
          command: ["/bin/sh", "-c"]
          # Rerunning a pod resumes its shard: finished episodes are skipped.
          args:
            - >-
              exec grapheqa eval
              --dataset synth:0..49
              --planner heuristic
              --orchestrator http://orchestrator:50050
              --shard "${JOB_COMPLETION_INDEX}/4"
              --out /results
          resources:
            requests:
              cpu: 250m
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 512Mi
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: eval-results
