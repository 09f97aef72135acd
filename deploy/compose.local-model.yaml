# A local model server for the planner, no API key: llama.cpp's server (xllamacpp) serving
# SmolLM2-135M-Instruct (deploy/docker/local-model.Dockerfile, installed as scripts/local-llm.sh
# installs it), with the planner and the orchestrator reading the config `scripts/local-llm.sh
# config` writes for it (deploy/k8s/overlays/local-model/grapheqa.toml, shared with the
# Kubernetes overlay):
#
#   docker compose -f deploy/compose.yaml -f deploy/compose.local-model.yaml up --build
#
# An override file rather than a profile: a profile only adds services, and the planner itself
# must change. Combines with compose.robot.yaml.
services:
  local-model:
    image: ${GRAPHEQA_LOCAL_MODEL_IMAGE:-grapheqa-local-model:latest}
    build:
      context: ..
      dockerfile: deploy/docker/local-model.Dockerfile
    restart: unless-stopped
    environment:
      # Generation threads; empty (the default) is every CPU of the machine.
      LOCAL_LLM_N_THREADS: ${LOCAL_LLM_N_THREADS:-}

  planner:
    environment:
      GRAPHEQA_CONFIG: /etc/grapheqa/grapheqa.toml
    volumes:
      - ./k8s/overlays/local-model/grapheqa.toml:/etc/grapheqa/grapheqa.toml:ro
    depends_on:
      local-model:
        condition: service_healthy

  # Its [orchestrator.deadlines] give a CPU-bound planning step time; the services stay as set in
  # compose.yaml (environment variables override the file).
  orchestrator:
    environment:
      GRAPHEQA_CONFIG: /etc/grapheqa/grapheqa.toml
    volumes:
      - ./k8s/overlays/local-model/grapheqa.toml:/etc/grapheqa/grapheqa.toml:ro
