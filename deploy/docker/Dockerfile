# syntax=docker/dockerfile:1
# One image for every GraphEQA-rs service; the command picks the service:
#   docker run grapheqa serve mapping
# Build from the repository root (BuildKit; `docker build` uses it by default):
#   docker build -f deploy/docker/Dockerfile -t grapheqa .
#   docker build -f deploy/docker/Dockerfile --build-arg VARIANT=cuda -t grapheqa:cuda .
#   docker buildx build -f deploy/docker/Dockerfile --platform linux/arm64 -t grapheqa:arm64 .
# The build stages run on the builder's own platform and cross-compile for the image's, so an
# arm64 image builds on an x86-64 machine without emulating the Rust build (only the last
# stage's package install runs emulated).

ARG RUST_VERSION=1.95
ARG ORT_VERSION=1.32.0
# cpu: ONNX Runtime's CPU library on Debian. cuda (linux/amd64): the same binary with
# onnxruntime-gpu's library on NVIDIA's CUDA + cuDNN runtime.
ARG VARIANT=cpu
# onnxruntime-gpu 1.32 links CUDA 13 (libcudart.so.13, libcublas.so.13) and loads cuDNN 9;
# Ubuntu 24.04 (glibc 2.39) because the binary is linked on bookworm (glibc 2.36), and a base
# with an older glibc runs it only while it happens to need no newer symbol.
ARG CUDA_IMAGE=nvidia/cuda:13.0.2-cudnn-runtime-ubuntu24.04

FROM --platform=$BUILDPLATFORM rust:${RUST_VERSION}-slim-bookworm AS chef
ARG TARGETARCH
# The image's Rust target, and its std plus a cross C compiler and linker (ring builds C) when it
# is not the builder's own.
RUN case "${TARGETARCH}" in \
      amd64) target=x86_64-unknown-linux-gnu pkg=x86-64 cc=x86_64 ;; \
      arm64) target=aarch64-unknown-linux-gnu pkg=aarch64 cc=aarch64 ;; \
      *) echo "TARGETARCH ${TARGETARCH}: this Dockerfile builds linux/amd64 and linux/arm64" >&2; exit 1 ;; \
    esac \
 && echo "$target" > /rust-target \
 && if [ "$(dpkg --print-architecture)" != "${TARGETARCH}" ]; then \
      apt-get update \
      && apt-get install -y --no-install-recommends "gcc-${pkg}-linux-gnu" "libc6-dev-${TARGETARCH}-cross" \
      && rm -rf /var/lib/apt/lists/* \
      && rustup target add "$target" \
      && printf '[target.%s]\nlinker = "%s-linux-gnu-gcc"\n' "$target" "$cc" >> "$CARGO_HOME/config.toml"; \
    fi \
 && cargo install --locked cargo-chef@0.1.73
WORKDIR /src

# cargo-chef splits the build so the dependency layer is cached until Cargo.lock changes.
FROM chef AS plan
COPY . .
RUN cargo chef prepare --recipe-path recipe.json

FROM chef AS build
ARG VARIANT
COPY --from=plan /src/recipe.json recipe.json
RUN cargo chef cook --release --locked --target "$(cat /rust-target)" --recipe-path recipe.json
COPY . .
# One binary for both variants: ort is loaded at run time, so the CUDA and TensorRT provider
# registration that `execution_providers` asks for is in every build and links nothing.
RUN case "${VARIANT}" in cpu|cuda) ;; *) echo "VARIANT ${VARIANT}: cpu or cuda" >&2; exit 1 ;; esac \
 && cargo build --release --locked --target "$(cat /rust-target)" --bin grapheqa \
 && cp "target/$(cat /rust-target)/release/grapheqa" /grapheqa

# ONNX Runtime's shared library for the memory service's SigLIP scorer and the perception
# service's segmenter, from the PyPI wheel of the image's platform (pip fetches it for that
# platform; nothing runs emulated). The cuda variant also takes the CUDA provider's library,
# which ONNX Runtime loads from its own directory.
FROM --platform=$BUILDPLATFORM python:3.11-slim-bookworm AS onnxruntime
ARG ORT_VERSION
ARG VARIANT
ARG TARGETARCH
RUN case "${VARIANT}/${TARGETARCH}" in \
      cpu/amd64) wheel=onnxruntime arch=x86_64 ;; \
      cpu/arm64) wheel=onnxruntime arch=aarch64 ;; \
      cuda/amd64) wheel=onnxruntime-gpu arch=x86_64 ;; \
      *) echo "VARIANT=${VARIANT} on ${TARGETARCH}: PyPI has no onnxruntime-gpu wheel for it" >&2; exit 1 ;; \
    esac \
 && pip install --no-cache-dir --no-deps --only-binary=:all: --python-version 3.11 \
      --platform "manylinux_2_28_${arch}" --target /ort "${wheel}==${ORT_VERSION}" \
 && mkdir /ort-lib && cp /ort/onnxruntime/capi/libonnxruntime*.so* /ort-lib/ \
 && ln -s "$(basename /ort-lib/libonnxruntime.so.*)" /ort-lib/libonnxruntime.so

FROM debian:bookworm-slim AS runtime-cpu
# NVIDIA's image sets NVIDIA_VISIBLE_DEVICES and NVIDIA_DRIVER_CAPABILITIES=compute,utility for
# the container toolkit, and carries libcudart, libcublas, libcurand and cuDNN.
FROM ${CUDA_IMAGE} AS runtime-cuda

# A stage of this file (runtime-cpu or runtime-cuda), which hadolint takes for an untagged image.
# hadolint ignore=DL3006
FROM runtime-${VARIANT}
RUN apt-get update \
 && apt-get install -y --no-install-recommends ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --create-home --home-dir /var/lib/grapheqa grapheqa
COPY --from=build /grapheqa /usr/local/bin/grapheqa
COPY --from=onnxruntime /ort-lib/ /usr/local/lib/onnxruntime/
COPY prompts /usr/share/grapheqa/prompts
ENV ORT_DYLIB_PATH=/usr/local/lib/onnxruntime/libonnxruntime.so \
    GRAPHEQA_PLANNER__PROMPTS_DIR=/usr/share/grapheqa/prompts \
    GRAPHEQA_ORCHESTRATOR__RECORD_DIR=/var/lib/grapheqa/episodes \
    GRAPHEQA_HEALTH_URL=http://127.0.0.1:50050
USER 10001
WORKDIR /var/lib/grapheqa
EXPOSE 50050 50051 50052 50053 50054 50055
# `grapheqa health` reads GRAPHEQA_HEALTH_URL: set it to the service's own port (compose and
# the manifests do).
HEALTHCHECK --interval=10s --timeout=5s --start-period=15s --retries=3 \
  CMD ["grapheqa", "health", "--timeout-s", "3"]
ENTRYPOINT ["grapheqa"]
CMD ["serve", "orchestrator"]
