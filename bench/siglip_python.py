#!/usr/bin/env python3
"""The Python peer of the memory service's SigLIP bench: the same frames through
transformers' SiglipImageProcessor and Python onnxruntime on the same ONNX model, and, when
PyTorch is installed, through transformers' SiglipModel (random weights, default = base
config). Prints one JSON line per backend: images per second and the time to score a new
question against 100 cached image embeddings.

usage: siglip_python.py MODEL_DIR THREADS BATCH
"""

import json
import sys
import time
from pathlib import Path

import numpy as np
import onnxruntime as ort
from PIL import Image

try:
    from transformers import SiglipImageProcessorPil as Processor
except ImportError:
    from transformers import SiglipImageProcessor as Processor

model_dir, threads, batch = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
frames = [Image.open(p).convert("RGB") for p in sorted((model_dir / "frames").glob("*.png"))]
processor = Processor()
ROUNDS = 3


def images_per_second(embed):
    embed(frames[:batch])  # warm-up
    start = time.perf_counter()
    for _ in range(ROUNDS):
        for i in range(0, len(frames), batch):
            embed(frames[i:i + batch])
    return ROUNDS * len(frames) / (time.perf_counter() - start)


def question_ms(embed_text, dim):
    cached = np.random.default_rng(0).standard_normal((100, dim)).astype(np.float32)
    cached /= np.linalg.norm(cached, axis=1, keepdims=True)
    times = []
    for _ in range(10):
        start = time.perf_counter()
        t = embed_text()
        t = t / np.linalg.norm(t)
        scores = 1 / (1 + np.exp(-(np.exp(4.7) * cached @ t - 12.9)))
        times.append(time.perf_counter() - start)
    assert scores.shape == (100,)
    return 1000 * float(np.median(times))


options = ort.SessionOptions()
options.intra_op_num_threads = threads
vision = ort.InferenceSession(str(model_dir / "vision_model.onnx"), options, providers=["CPUExecutionProvider"])
text = ort.InferenceSession(str(model_dir / "text_model.onnx"), options, providers=["CPUExecutionProvider"])
ids = np.zeros((1, 64), dtype=np.int64)
ids[0, :3] = [3, 4, 1]


def ort_embed(images):
    pixels = processor(images=images, return_tensors="np")["pixel_values"]
    return vision.run(["pooler_output"], {"pixel_values": pixels})[0]


print(json.dumps({
    "backend": f"Python onnxruntime {ort.__version__} + SiglipImageProcessor",
    "images_per_s": images_per_second(ort_embed),
    "question_vs_100_ms": question_ms(lambda: text.run(["pooler_output"], {"input_ids": ids})[0][0], 768),
}), flush=True)

try:
    import torch
except ImportError:
    print(json.dumps({"backend": "PyTorch transformers", "skipped": "torch is not installed"}))
    sys.exit(0)

from transformers import SiglipConfig, SiglipModel  # noqa: E402

torch.set_num_threads(threads)
model = SiglipModel(SiglipConfig()).eval()
tids = torch.from_numpy(ids)


def torch_embed(images):
    pixels = processor(images=images, return_tensors="pt")["pixel_values"]
    with torch.inference_mode():
        return model.get_image_features(pixel_values=pixels)


def torch_text():
    with torch.inference_mode():
        out = model.get_text_features(input_ids=tids)
    return (out if isinstance(out, torch.Tensor) else out.pooler_output)[0].numpy()


print(json.dumps({
    "backend": f"PyTorch {torch.__version__} transformers SiglipModel",
    "images_per_s": images_per_second(torch_embed),
    "question_vs_100_ms": question_ms(torch_text, 768),
}), flush=True)
