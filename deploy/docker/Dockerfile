# syntax=docker/dockerfile:1
# One image for every GraphEQA-rs service; the command picks the service:
#   docker run grapheqa serve mapping
# Build from the repository root:  docker build -f deploy/docker/Dockerfile -t grapheqa .

ARG RUST_VERSION=1.95
ARG ORT_VERSION=1.32.0

# cargo-chef splits the build so the dependency layer is cached until Cargo.lock changes.
FROM rust:${RUST_VERSION}-slim-bookworm AS chef
RUN cargo install --locked cargo-chef@0.1.73
WORKDIR /src

FROM chef AS plan
COPY . .
RUN cargo chef prepare --recipe-path recipe.json

FROM chef AS build
COPY --from=plan /src/recipe.json recipe.json
RUN cargo chef cook --release --locked --recipe-path recipe.json
COPY . .
RUN cargo build --release --locked --bin grapheqa

# ONNX Runtime's shared library for the memory service's SigLIP scorer, from the PyPI wheel.
FROM python:3.11-slim-bookworm AS onnxruntime
ARG ORT_VERSION
RUN pip install --no-cache-dir --target /ort "onnxruntime==${ORT_VERSION}" \
 && mkdir /ort-lib && cp /ort/onnxruntime/capi/libonnxruntime.so.* /ort-lib/ \
 && ln -s "$(basename /ort-lib/libonnxruntime.so.*)" /ort-lib/libonnxruntime.so

FROM debian:bookworm-slim
RUN apt-get update \
 && apt-get install -y --no-install-recommends ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --create-home --home-dir /var/lib/grapheqa grapheqa
COPY --from=build /src/target/release/grapheqa /usr/local/bin/grapheqa
COPY --from=onnxruntime /ort-lib/ /usr/local/lib/onnxruntime/
COPY prompts /usr/share/grapheqa/prompts
ENV ORT_DYLIB_PATH=/usr/local/lib/onnxruntime/libonnxruntime.so \
    GRAPHEQA_PLANNER__PROMPTS_DIR=/usr/share/grapheqa/prompts \
    GRAPHEQA_ORCHESTRATOR__RECORD_DIR=/var/lib/grapheqa/episodes \
    GRAPHEQA_HEALTH_URL=http://127.0.0.1:50050
USER 10001
WORKDIR /var/lib/grapheqa
EXPOSE 50050 50051 50052 50053 50054
# `grapheqa health` reads GRAPHEQA_HEALTH_URL: set it to the service's own port (compose and
# the manifests do).
HEALTHCHECK --interval=10s --timeout=5s --start-period=15s --retries=3 \
  CMD ["grapheqa", "health", "--timeout-s", "3"]
ENTRYPOINT ["grapheqa"]
CMD ["serve", "orchestrator"]
