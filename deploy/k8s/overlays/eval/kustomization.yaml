# Evaluation at scale: the services of base plus an Indexed Job whose pods each run one shard
# of a benchmark against the in-cluster orchestrator, writing to a shared volume.
#   kubectl apply -k deploy/k8s/overlays/eval
# Then merge the shards (see eval-job.yaml and docs/deployment.md).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ../../base
  - eval-job.yaml
patches:
  # Room for several concurrent episodes per replica.
  - target:
      kind: Deployment
      name: orchestrator
    patch: |
      - op: replace
        path: /spec/replicas
        value: 2
