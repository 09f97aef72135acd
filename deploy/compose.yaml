# GraphEQA-rs next to a robot (or with the built-in simulator): one container per service,
# wired by service name, plus an OpenTelemetry collector and Jaeger for traces.
#
#   cp deploy/.env.example deploy/.env      # API keys; deploy/.env is git-ignored
#   docker compose -f deploy/compose.yaml up --build
#   grapheqa health http://127.0.0.1:50050
#
# "My robot is the environment": add deploy/compose.robot.yaml (see docs/deployment.md).
# A camera without a semantic sensor: put a YOLO-seg model and its [perception] table in
# deploy/perception/ (see perception.example.toml), then
#   GRAPHEQA_PERCEPTION_URL=http://perception:50055 docker compose -f deploy/compose.yaml \
#     --profile perception up

x-grapheqa: &grapheqa
  image: ${GRAPHEQA_IMAGE:-grapheqa:latest}
  build:
    context: ..
    dockerfile: deploy/docker/Dockerfile
  restart: unless-stopped

services:
  sim:
    <<: *grapheqa
    command: ["serve", "sim"]
    environment:
      GRAPHEQA_HEALTH_URL: http://127.0.0.1:50054
      GRAPHEQA_SIM__SERVER__ADDR: 0.0.0.0:50054
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
      OTEL_SERVICE_NAME: grapheqa-sim
      RUST_LOG: ${RUST_LOG:-info}

  mapping:
    <<: *grapheqa
    command: ["serve", "mapping"]
    environment:
      GRAPHEQA_HEALTH_URL: http://127.0.0.1:50051
      GRAPHEQA_MAPPING__SERVER__ADDR: 0.0.0.0:50051
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
      OTEL_SERVICE_NAME: grapheqa-mapping
      RUST_LOG: ${RUST_LOG:-info}

  memory:
    <<: *grapheqa
    command: ["serve", "memory"]
    environment:
      GRAPHEQA_HEALTH_URL: http://127.0.0.1:50052
      GRAPHEQA_MEMORY__SERVER__ADDR: 0.0.0.0:50052
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
      OTEL_SERVICE_NAME: grapheqa-memory
      RUST_LOG: ${RUST_LOG:-info}

  # Instance segmentation for frames without it; needs a model, so it starts with
  # `--profile perception` (and the orchestrator routes through it when GRAPHEQA_PERCEPTION_URL
  # is set).
  perception:
    <<: *grapheqa
    command: ["serve", "perception"]
    profiles: ["perception"]
    environment:
      GRAPHEQA_CONFIG: /etc/grapheqa/perception/grapheqa.toml
      GRAPHEQA_HEALTH_URL: http://127.0.0.1:50055
      GRAPHEQA_PERCEPTION__SERVER__ADDR: 0.0.0.0:50055
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
      OTEL_SERVICE_NAME: grapheqa-perception
      RUST_LOG: ${RUST_LOG:-info}
    volumes:
      - ./perception:/etc/grapheqa/perception:ro

  planner:
    <<: *grapheqa
    command: ["serve", "planner"]
    environment:
      GRAPHEQA_HEALTH_URL: http://127.0.0.1:50053
      GRAPHEQA_PLANNER__SERVER__ADDR: 0.0.0.0:50053
      # Keys come from deploy/.env (git-ignored); empty keys are fine for the heuristic planner.
      OPENAI_API_KEY: ${OPENAI_API_KEY:-}
      GEMINI_API_KEY: ${GEMINI_API_KEY:-}
      ANTHROPIC_API_KEY: ${ANTHROPIC_API_KEY:-}
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
      OTEL_SERVICE_NAME: grapheqa-planner
      RUST_LOG: ${RUST_LOG:-info}

  orchestrator:
    <<: *grapheqa
    command: ["serve", "orchestrator"]
    ports:
      - "50050:50050"
    environment:
      GRAPHEQA_HEALTH_URL: http://127.0.0.1:50050
      GRAPHEQA_ORCHESTRATOR__SERVER__ADDR: 0.0.0.0:50050
      GRAPHEQA_ORCHESTRATOR__SERVICES__ENVIRONMENT: ${GRAPHEQA_ENVIRONMENT_URL:-http://sim:50054}
      # With `--scale mapping=N` (or memory) the name resolves to every container, and each
      # episode's sessions are placed on one of them.
      GRAPHEQA_ORCHESTRATOR__SERVICES__MAPPING: http://mapping:50051
      GRAPHEQA_ORCHESTRATOR__SERVICES__MEMORY: http://memory:50052
      GRAPHEQA_ORCHESTRATOR__SERVICES__PLANNER: http://planner:50053
      # Empty: no perception; frames without segmentation go through it when set.
      GRAPHEQA_ORCHESTRATOR__SERVICES__PERCEPTION: ${GRAPHEQA_PERCEPTION_URL:-}
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
      OTEL_SERVICE_NAME: grapheqa-orchestrator
      RUST_LOG: ${RUST_LOG:-info}
    volumes:
      - episodes:/var/lib/grapheqa/episodes
    depends_on:
      - mapping
      - memory
      - planner

  otel-collector:
    image: otel/opentelemetry-collector-contrib:0.115.1
    command: ["--config=/etc/otelcol/config.yaml"]
    volumes:
      - ./otel-collector.yaml:/etc/otelcol/config.yaml:ro
    depends_on:
      - jaeger

  jaeger:
    image: jaegertracing/all-in-one:1.64.0
    environment:
      COLLECTOR_OTLP_ENABLED: "true"
    ports:
      - "16686:16686"

volumes:
  episodes:
