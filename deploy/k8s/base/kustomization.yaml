# GraphEQA-rs on Kubernetes: one Deployment + Service per service, gRPC health probes,
# HPAs for mapping/memory (CPU-bound) and the planner (API-bound), config in a ConfigMap,
# API keys from the Secret grapheqa-api-keys (created out of band, see docs/deployment.md).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
labels:
  - pairs:
      app.kubernetes.io/part-of: grapheqa
resources:
  - sim.yaml
  - mapping.yaml
  - memory.yaml
  - planner.yaml
  - perception.yaml
  - orchestrator.yaml
  - hpa.yaml
configMapGenerator:
  - name: grapheqa-config
    files:
      - grapheqa.toml
  - name: grapheqa-env
    literals:
      - RUST_LOG=info
      - OTEL_EXPORTER_OTLP_ENDPOINT=http://otel-collector.observability:4317
# Point this at the registry you push the image to:
#   kustomize edit set image grapheqa=<registry>/grapheqa:<tag>
images:
  - name: grapheqa
    newTag: "0.1.0"
