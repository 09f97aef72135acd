#!/usr/bin/env bash
# Validates the deployment files without a Docker engine or a cluster: the compose files parse
# and resolve, every kustomize overlay renders and validates against the Kubernetes schemas,
# and the Dockerfile passes hadolint.
set -euo pipefail
cd "$(dirname "$0")"

if docker compose version >/dev/null 2>&1; then compose=(docker compose); else compose=(docker-compose); fi
"${compose[@]}" -f compose.yaml config -q
GRAPHEQA_ENVIRONMENT_URL=http://192.0.2.10:50054 \
  "${compose[@]}" -f compose.yaml -f compose.robot.yaml config -q
echo "compose: compose.yaml and compose.robot.yaml resolve"

rendered=$(mktemp -d)
trap 'rm -rf "$rendered"' EXIT
for overlay in k8s/base k8s/overlays/eval k8s/overlays/robot; do
  out="$rendered/$(echo "$overlay" | tr / -).yaml"
  kubectl kustomize "$overlay" > "$out"
  kubernetes-validate --strict --kubernetes-version 1.32.0 --quiet "$out"
  echo "kustomize: $overlay renders $(grep -c '^kind:' "$out") valid objects"
done

hadolint --config docker/.hadolint.yaml docker/Dockerfile
echo "hadolint: docker/Dockerfile clean"
