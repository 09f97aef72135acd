#!/usr/bin/env bash
# SigLIP-base-sized scoring speed of the memory service against Python peers, in one run on
# the same ONNX model and frames: images per second (preprocessing + vision model, batches of
# $BATCH) and the time to score a new question against 100 cached frames.
#
#   bench/memory_siglip.sh            # THREADS=2 BATCH=8 by default
#
# Needs the Python packages of services/memory/testdata/make_tiny_siglip.py; PyTorch is used
# when installed (PyPI's torch wheels with their CUDA dependencies are several GB, so this
# project does not install it; without it the peer is Python onnxruntime on the same model).
set -euo pipefail
cd "$(dirname "$0")/.."
THREADS="${THREADS:-2}"
BATCH="${BATCH:-8}"
MODEL_DIR="${MODEL_DIR:-target/bench-siglip-base}"
python3 -m pip install --quiet --disable-pip-version-check onnx onnxruntime tokenizers numpy transformers pillow >&2
if [ ! -f "$MODEL_DIR/vision_model.onnx" ]; then
  python3 bench/make_siglip_base.py "$MODEL_DIR" >&2
fi
MODEL_DIR="$(realpath "$MODEL_DIR")"   # cargo runs benches in the crate's directory
ORT_DYLIB_PATH="$(scripts/install-onnxruntime.sh)"
export ORT_DYLIB_PATH
results="$(mktemp)"
SIGLIP_BENCH_MODEL_DIR="$MODEL_DIR" SIGLIP_BENCH_THREADS="$THREADS" SIGLIP_BENCH_BATCH="$BATCH" \
  cargo bench --locked -p grapheqa-memory --bench siglip_throughput 2>/dev/null | grep '^{' >>"$results"
python3 bench/siglip_python.py "$MODEL_DIR" "$THREADS" "$BATCH" 2>/dev/null | grep '^{' >>"$results"
python3 - "$results" "$THREADS" "$BATCH" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
rust = rows[0]
print(f"SigLIP-base-sized model, random weights, 16 frames 640x480, {sys.argv[2]} threads, batch {sys.argv[3]}")
print(f"{'backend':<66} {'images/s':>9} {'Rust/this':>9} {'new question vs 100 cached':>27}")
for r in rows:
    if "skipped" in r:
        print(f"{r['backend']:<66} {'skipped: ' + r['skipped']}")
        continue
    ratio = rust["images_per_s"] / r["images_per_s"]
    print(f"{r['backend']:<66} {r['images_per_s']:>9.2f} {ratio:>9.2f} {r['question_vs_100_ms']:>24.1f} ms")
print(f"re-scoring 100 cached frames against a cached question (Rust): {rust['rescore_100_us']:.1f} us")
PY
