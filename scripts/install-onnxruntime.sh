#!/usr/bin/env bash
# Installs ONNX Runtime's shared library from the PyPI `onnxruntime` wheel (the memory
# service's SigLIP scorer loads it at run time; nothing is downloaded at build time) and
# prints the path to export:
#
#   export ORT_DYLIB_PATH="$(scripts/install-onnxruntime.sh)"
#
# ort 2.0.0-rc.15 is built for ONNX Runtime 1.31+; the wheel version is pinned here.
set -euo pipefail
ORT_VERSION="${ORT_VERSION:-1.32.0}"
python3 -m pip install --quiet --disable-pip-version-check "onnxruntime==${ORT_VERSION}" >&2
python3 - <<'PY'
import glob, os, sys
import onnxruntime
capi = os.path.join(os.path.dirname(onnxruntime.__file__), "capi")
libs = sorted(glob.glob(os.path.join(capi, "libonnxruntime.so.*")))
if not libs:
    sys.exit(f"no libonnxruntime.so.* in {capi}")
print(libs[-1])
PY
