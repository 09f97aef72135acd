#!/usr/bin/env python3
"""Writes a SigLIP-base-sized ONNX vision/text pair with random weights, for speed only.

No PyTorch and no hub here, so the graphs are built op by op with `onnx.helper`, shaped as
google/siglip-base-patch16-224: 16x16 patches of 224x224 images (196 tokens), width 768,
12 pre-LayerNorm encoder layers with 12 heads and a 3072 GELU MLP, a final LayerNorm and
the attention-pooling head (one probe query) for images; 64 tokens, a 32000-word
vocabulary, the same encoder and a last-token linear head for text. Same input and output
names as the real export. Also writes tokenizer.json (a word-level stand-in: tokenising is
not what is timed), siglip.json and 16 test frames of 640x480 (the simulator's camera).

usage: make_siglip_base.py OUT_DIR
"""

import json
import sys
from pathlib import Path

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper
from PIL import Image
from tokenizers import Tokenizer, models, pre_tokenizers, processors

WIDTH, HEADS, MLP, LAYERS = 768, 12, 3072, 12
PATCH, SIDE, TEXT_LENGTH, VOCAB = 16, 224, 64, 32000
rng = np.random.default_rng(7)


class Graph:
    def __init__(self):
        self.nodes, self.inits, self.n = [], [], 0

    def name(self, base):
        self.n += 1
        return f"{base}_{self.n}"

    def weight(self, shape, scale=0.02):
        name = self.name("w")
        self.inits.append(numpy_helper.from_array(
            (rng.standard_normal(shape) * scale).astype(np.float32), name))
        return name

    def const(self, values, dtype=np.int64):
        name = self.name("c")
        self.inits.append(numpy_helper.from_array(np.array(values, dtype=dtype), name))
        return name

    def op(self, op_type, inputs, **attrs):
        out = self.name(op_type.lower())
        self.nodes.append(helper.make_node(op_type, inputs, [out], **attrs))
        return out

    def linear(self, x, d_in, d_out):
        return self.op("Add", [self.op("MatMul", [x, self.weight((d_in, d_out))]),
                               self.weight((d_out,))])

    def layer_norm(self, x):
        ones = self.const(np.ones(WIDTH), np.float32)
        zeros = self.const(np.zeros(WIDTH), np.float32)
        return self.op("LayerNormalization", [x, ones, zeros], axis=-1, epsilon=1e-6)

    def gelu(self, x):
        # 0.5 x (1 + erf(x / sqrt 2))
        inner = self.op("Erf", [self.op("Mul", [x, self.const(1 / np.sqrt(2), np.float32)])])
        plus = self.op("Add", [inner, self.const(1.0, np.float32)])
        return self.op("Mul", [self.op("Mul", [x, plus]), self.const(0.5, np.float32)])

    def heads(self, x):  # [N, T, D] -> [N, H, T, D/H]
        shaped = self.op("Reshape", [x, self.const([0, -1, HEADS, WIDTH // HEADS])])
        return self.op("Transpose", [shaped], perm=[0, 2, 1, 3])

    def attention(self, q_in, kv_in):
        q = self.heads(self.linear(q_in, WIDTH, WIDTH))
        k = self.heads(self.linear(kv_in, WIDTH, WIDTH))
        v = self.heads(self.linear(kv_in, WIDTH, WIDTH))
        kt = self.op("Transpose", [k], perm=[0, 1, 3, 2])
        scores = self.op("Mul", [self.op("MatMul", [q, kt]),
                                 self.const(1 / np.sqrt(WIDTH // HEADS), np.float32)])
        mixed = self.op("MatMul", [self.op("Softmax", [scores], axis=-1), v])
        merged = self.op("Reshape", [self.op("Transpose", [mixed], perm=[0, 2, 1, 3]),
                                     self.const([0, -1, WIDTH])])
        return self.linear(merged, WIDTH, WIDTH)

    def mlp(self, x):
        return self.linear(self.gelu(self.linear(x, WIDTH, MLP)), MLP, WIDTH)

    def encoder(self, x):
        for _ in range(LAYERS):
            h = self.layer_norm(x)
            x = self.op("Add", [x, self.attention(h, h)])
            x = self.op("Add", [x, self.mlp(self.layer_norm(x))])
        return self.layer_norm(x)


def save(g, inputs, outputs, path):
    graph = helper.make_graph(g.nodes, path.stem, inputs, outputs, g.inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    onnx.save(model, path)


def vision(path):
    g = Graph()
    patches = g.op("Conv", ["pixel_values", g.weight((WIDTH, 3, PATCH, PATCH)), g.weight((WIDTH,))],
                   strides=[PATCH, PATCH])
    tokens = g.op("Transpose", [g.op("Reshape", [patches, g.const([0, WIDTH, -1])])], perm=[0, 2, 1])
    x = g.op("Add", [tokens, g.weight((1, (SIDE // PATCH) ** 2, WIDTH))])
    hidden = g.encoder(x)
    g.nodes.append(helper.make_node("Identity", [hidden], ["last_hidden_state"]))
    # Attention-pooling head: one learned probe attends over the tokens, then an MLP.
    batch = g.op("Slice", [g.op("Shape", [hidden]), g.const([0]), g.const([1])])
    probe = g.op("Expand", [g.weight((1, 1, WIDTH)), g.op("Concat", [batch, g.const([1, 1])], axis=0)])
    pooled = g.attention(probe, hidden)
    pooled = g.op("Add", [pooled, g.mlp(g.layer_norm(pooled))])
    flat = g.op("Reshape", [pooled, g.const([-1, WIDTH])])
    g.nodes.append(helper.make_node("Identity", [flat], ["pooler_output"]))
    save(g,
         [helper.make_tensor_value_info("pixel_values", TensorProto.FLOAT, ["batch", 3, SIDE, SIDE])],
         [helper.make_tensor_value_info("last_hidden_state", TensorProto.FLOAT, ["batch", 196, WIDTH]),
          helper.make_tensor_value_info("pooler_output", TensorProto.FLOAT, ["batch", WIDTH])],
         path)


def text(path):
    g = Graph()
    x = g.op("Add", [g.op("Gather", [g.weight((VOCAB, WIDTH)), "input_ids"], axis=0),
                     g.weight((1, TEXT_LENGTH, WIDTH))])
    hidden = g.encoder(x)
    g.nodes.append(helper.make_node("Identity", [hidden], ["last_hidden_state"]))
    last = g.op("Gather", [hidden, g.const(TEXT_LENGTH - 1)], axis=1)
    g.nodes.append(helper.make_node("Identity", [g.linear(last, WIDTH, WIDTH)], ["pooler_output"]))
    save(g,
         [helper.make_tensor_value_info("input_ids", TensorProto.INT64, ["batch", TEXT_LENGTH])],
         [helper.make_tensor_value_info("last_hidden_state", TensorProto.FLOAT, ["batch", TEXT_LENGTH, WIDTH]),
          helper.make_tensor_value_info("pooler_output", TensorProto.FLOAT, ["batch", WIDTH])],
         path)


def main():
    out = Path(sys.argv[1])
    (out / "frames").mkdir(parents=True, exist_ok=True)
    vision(out / "vision_model.onnx")
    text(out / "text_model.onnx")
    words = ["<pad>", "</s>", "<unk>", "sofa", "bed", "lamp", "kitchen", "sink", "red", "blue"]
    tok = Tokenizer(models.WordLevel({w: i for i, w in enumerate(words)}, unk_token="<unk>"))
    tok.pre_tokenizer = pre_tokenizers.Whitespace()
    tok.post_processor = processors.TemplateProcessing(single="$A </s>", special_tokens=[("</s>", 1)])
    tok.save(str(out / "tokenizer.json"))
    (out / "siglip.json").write_text(json.dumps({"logit_scale": 4.7, "logit_bias": -12.9}))
    for i in range(16):
        y, x = np.mgrid[0:480, 0:640]
        frame = np.stack([(x * (i + 1)) % 256, (y * 3 + i * 17) % 256,
                          rng.integers(0, 256, (480, 640))], -1).astype(np.uint8)
        Image.fromarray(frame, "RGB").save(out / "frames" / f"{i:02}.png")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
