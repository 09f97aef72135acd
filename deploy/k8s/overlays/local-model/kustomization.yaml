# The services of base with a local model server for the planner instead of a model API:
# llama.cpp's server (xllamacpp) serving SmolLM2-135M-Instruct (deploy/docker/local-model.Dockerfile), and
# grapheqa.toml = base's grapheqa.toml + `scripts/local-llm.sh config --base-url
# http://local-model:8080/v1` (deploy/check.sh fails when it is not; the command that rewrites
# it is in check.sh), so the planner and the orchestrator read the settings the script writes.
#   kustomize edit set image grapheqa-local-model=<registry>/grapheqa-local-model:<tag>
#   kubectl apply -k deploy/k8s/overlays/local-model
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
labels:
  - pairs:
      app.kubernetes.io/part-of: grapheqa
resources:
  - ../../base
  - local-model.yaml
configMapGenerator:
  - name: grapheqa-config
    behavior: replace
    files:
      - grapheqa.toml
images:
  - name: grapheqa-local-model
    newTag: "0.1.0"
