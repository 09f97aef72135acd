#!/usr/bin/env python3
"""Makes the tiny SigLIP pair the memory service's tests load, and what they must reproduce.

Writes services/memory/testdata/tiny-siglip/:
  vision_model.onnx  pixel_values [batch, 3, 224, 224] -> last_hidden_state, pooler_output
  text_model.onnx    input_ids [batch, 64] (int64)     -> last_hidden_state, pooler_output
  tokenizer.json     a small Unigram/Metaspace tokenizer with </s> appended, like SigLIP's
  siglip.json        logit_scale (raw; exp() is applied) and logit_bias
  images/*.png       test images (two not 224x224, so resizing is exercised)
  expected.json      texts, image files, and SigLIP scores computed by Python onnxruntime on
                     transformers' SiglipImageProcessor output
  pixel_values/*.f16 that processor's tensors (float16, [3, 224, 224]) for the parity test

The input and output names are SigLIP's as optimum exports them; the weights are random
(seeded). Needs: pip install onnx onnxruntime tokenizers numpy transformers pillow
(no torch: the processor falls back to its PIL backend).
"""

import json
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
from onnx import TensorProto, helper, numpy_helper
from PIL import Image
from tokenizers import Tokenizer, decoders, models, pre_tokenizers, processors

try:  # transformers >= 5 names the PIL backend; older versions have only the one class.
    from transformers import SiglipImageProcessorPil as Processor
except ImportError:
    from transformers import SiglipImageProcessor as Processor

OUT = Path(__file__).resolve().parent / "tiny-siglip"
DIM = 16
PATCH = 16
SIDE = 224
TEXT_LENGTH = 64
LOGIT_SCALE = float(np.log(10.0))
LOGIT_BIAS = -1.0
rng = np.random.default_rng(20251213)


def save(graph, path):
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, path)


def vision_model(path):
    conv_w = numpy_helper.from_array(
        (rng.standard_normal((DIM, 3, PATCH, PATCH)) * 0.05).astype(np.float32), "patch_w")
    conv_b = numpy_helper.from_array((rng.standard_normal(DIM) * 0.1).astype(np.float32), "patch_b")
    head = numpy_helper.from_array(rng.standard_normal((DIM, DIM)).astype(np.float32), "head_w")
    shape = numpy_helper.from_array(np.array([0, DIM, -1], dtype=np.int64), "flat")
    nodes = [
        helper.make_node("Conv", ["pixel_values", "patch_w", "patch_b"], ["patches"],
                         strides=[PATCH, PATCH]),
        helper.make_node("Reshape", ["patches", "flat"], ["tokens_t"]),
        helper.make_node("Transpose", ["tokens_t"], ["last_hidden_state"], perm=[0, 2, 1]),
        helper.make_node("ReduceMean", ["last_hidden_state"], ["mean"], axes=[1], keepdims=0),
        helper.make_node("Tanh", ["mean"], ["act"]),
        helper.make_node("MatMul", ["act", "head_w"], ["pooler_output"]),
    ]
    graph = helper.make_graph(
        nodes, "tiny_siglip_vision",
        [helper.make_tensor_value_info("pixel_values", TensorProto.FLOAT,
                                       ["batch_size", 3, SIDE, SIDE])],
        [helper.make_tensor_value_info("last_hidden_state", TensorProto.FLOAT,
                                       ["batch_size", (SIDE // PATCH) ** 2, DIM]),
         helper.make_tensor_value_info("pooler_output", TensorProto.FLOAT, ["batch_size", DIM])],
        [conv_w, conv_b, head, shape])
    save(graph, path)


def text_model(path, vocab_size):
    table = numpy_helper.from_array(rng.standard_normal((vocab_size, DIM)).astype(np.float32), "embed")
    head = numpy_helper.from_array(rng.standard_normal((DIM, DIM)).astype(np.float32), "head_w")
    nodes = [
        helper.make_node("Gather", ["embed", "input_ids"], ["last_hidden_state"], axis=0),
        helper.make_node("ReduceMean", ["last_hidden_state"], ["mean"], axes=[1], keepdims=0),
        helper.make_node("MatMul", ["mean", "head_w"], ["pooler_output"]),
    ]
    graph = helper.make_graph(
        nodes, "tiny_siglip_text",
        [helper.make_tensor_value_info("input_ids", TensorProto.INT64, ["batch_size", TEXT_LENGTH])],
        [helper.make_tensor_value_info("last_hidden_state", TensorProto.FLOAT,
                                       ["batch_size", TEXT_LENGTH, DIM]),
         helper.make_tensor_value_info("pooler_output", TensorProto.FLOAT, ["batch_size", DIM])],
        [table, head])
    save(graph, path)


def tokenizer():
    words = ["sofa", "couch", "bed", "red", "blue", "lamp", "kitchen", "sink", "chair", "photo",
             "of", "a", "the", "table", "pillow", "living", "room"]
    pieces = [("<pad>", 0.0), ("</s>", 0.0), ("<unk>", 0.0), ("\u2581", -2.0)]
    pieces += [("\u2581" + w, -3.0 - i * 0.1) for i, w in enumerate(words)]
    pieces += [(c, -6.0) for c in "abcdefghijklmnopqrstuvwxyz"]
    tok = Tokenizer(models.Unigram(pieces, unk_id=2, byte_fallback=False))
    tok.pre_tokenizer = pre_tokenizers.Metaspace(replacement="\u2581", prepend_scheme="always")
    tok.decoder = decoders.Metaspace(replacement="\u2581", prepend_scheme="always")
    tok.post_processor = processors.TemplateProcessing(
        single="$A </s>", special_tokens=[("</s>", 1)])
    return tok, len(pieces)


def images():
    y, x = np.mgrid[0:SIDE, 0:SIDE]
    gradient = np.stack([x * 255 // SIDE, y * 255 // SIDE, (x + y) * 255 // (2 * SIDE)], -1)
    checker = (((x // 28) + (y // 28)) % 2)[..., None] * np.array([220, 40, 30]) + 20
    noise = rng.integers(0, 256, (61, 97, 3))
    yy, xx = np.mgrid[0:240, 0:320]
    stripes = np.stack([(xx % 40 < 20) * 200 + 30, (yy % 30 < 10) * 180 + 40,
                        np.full_like(xx, 90)], -1)
    return {
        "gradient.png": gradient, "checker.png": checker,
        "noise_97x61.png": noise, "stripes_320x240.png": stripes,
    }


def main():
    (OUT / "images").mkdir(parents=True, exist_ok=True)
    (OUT / "pixel_values").mkdir(exist_ok=True)
    tok, vocab_size = tokenizer()
    tok.save(str(OUT / "tokenizer.json"))
    vision_model(OUT / "vision_model.onnx")
    text_model(OUT / "text_model.onnx", vocab_size)
    (OUT / "siglip.json").write_text(
        json.dumps({"logit_scale": LOGIT_SCALE, "logit_bias": LOGIT_BIAS}, indent=2) + "\n")

    names = []
    for name, array in images().items():
        Image.fromarray(array.astype(np.uint8), "RGB").save(OUT / "images" / name)
        names.append(name)
    processor = Processor()
    loaded = [Image.open(OUT / "images" / n).convert("RGB") for n in names]
    pixel_values = processor(images=loaded, return_tensors="np")["pixel_values"].astype(np.float32)
    for name, pv, img in zip(names, pixel_values, loaded):
        if img.size != (SIDE, SIDE):
            pv.astype("<f2").tofile(OUT / "pixel_values" / (Path(name).stem + ".f16"))

    vision = ort.InferenceSession(str(OUT / "vision_model.onnx"), providers=["CPUExecutionProvider"])
    text = ort.InferenceSession(str(OUT / "text_model.onnx"), providers=["CPUExecutionProvider"])
    image_embeds = vision.run(["pooler_output"], {"pixel_values": pixel_values})[0]
    image_embeds /= np.linalg.norm(image_embeds, axis=-1, keepdims=True)

    texts = ["sofa", "red bed", "kitchen sink lamp", "a photo of a chair", "living room pillow"]
    tok.enable_padding(length=TEXT_LENGTH, pad_id=0, pad_token="<pad>")
    tok.enable_truncation(TEXT_LENGTH)
    ids = np.array([e.ids for e in tok.encode_batch(texts)], dtype=np.int64)
    text_embeds = text.run(["pooler_output"], {"input_ids": ids})[0]
    text_embeds /= np.linalg.norm(text_embeds, axis=-1, keepdims=True)

    logits = np.exp(LOGIT_SCALE) * text_embeds @ image_embeds.T + LOGIT_BIAS
    scores = 1.0 / (1.0 + np.exp(-logits))
    expected = {
        "images": names,
        "texts": texts,
        "input_ids": ids[:, :8].tolist(),
        "scores": scores.astype(float).tolist(),
        "generator": f"make_tiny_siglip.py, onnxruntime {ort.__version__}",
    }
    (OUT / "expected.json").write_text(json.dumps(expected, indent=2) + "\n")
    print(f"wrote {OUT}; score range {scores.min():.3f}..{scores.max():.3f}")


if __name__ == "__main__":
    main()
