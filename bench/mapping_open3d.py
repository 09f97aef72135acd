#!/usr/bin/env python3
"""TSDF integration speed: grapheqa-mapping versus Open3D's VoxelBlockGrid on CPU, same frames.

Exports simulator frames of a 10-room house (640x480, HFOV 120 deg) with the Rust example
`open3d_frames`, which also times grapheqa-mapping's integration on them; then integrates the
same depth + colour with Open3D (voxel 0.1 m, 8^3 blocks, truncation 3 voxels = 0.3 m, depth
0.1-6 m, CPU) and prints both per-frame times and the ratio. Both sides run two passes over the
frames and time the second (map already allocated), band/block search included.

    python3 -m pip install open3d numpy
    python3 bench/mapping_open3d.py [--seed 3] [--rooms 10] [--every 4] [--count 60]

Not part of CI (open3d is a large optional download).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def export_frames(out: Path, args: argparse.Namespace) -> None:
    repo = Path(__file__).resolve().parent.parent
    command = [
        "cargo", "run", "--quiet", "--release", "-p", "grapheqa-mapping", "--example", "open3d_frames",
        "--", str(out), str(args.seed), str(args.rooms), str(args.every), str(args.count),
    ]
    subprocess.run(command, cwd=repo, check=True)


def open3d_times(out: Path, threads: int) -> tuple[list[float], int]:
    import open3d as o3d
    import open3d.core as o3c

    meta = json.loads((out / "frames.json").read_text())
    device = o3c.Device("CPU:0")
    intrinsic = o3c.Tensor(
        [[meta["fx"], 0, meta["cx"]], [0, meta["fy"], meta["cy"]], [0, 0, 1]], o3c.float64
    )
    # Open3D's pinhole model puts pixel centres at integers; ours (and the simulator's) at
    # +0.5, so shift the principal point by half a pixel to describe the same rays.
    intrinsic[0, 2] = meta["cx"] - 0.5
    intrinsic[1, 2] = meta["cy"] - 0.5
    extrinsics = [
        o3c.Tensor(np.array(m, dtype=np.float64).reshape(4, 4)) for m in meta["camera_from_world"]
    ]
    frames = []
    for index in range(len(extrinsics)):
        depth = np.load(out / f"frame_{index:04d}_depth.npy")
        depth = np.where(depth >= float(meta["min_depth_m"]), depth, 0.0).astype(np.float32)
        rgb = np.load(out / f"frame_{index:04d}_rgb.npy").astype(np.float32) / 255.0
        frames.append((o3d.t.geometry.Image(o3c.Tensor(depth)), o3d.t.geometry.Image(o3c.Tensor(rgb))))
    voxel = float(meta["voxel_size_m"])
    multiplier = float(meta["truncation_m"]) / voxel
    depth_max = float(meta["max_depth_m"])
    grid = o3d.t.geometry.VoxelBlockGrid(
        attr_names=("tsdf", "weight", "color"),
        attr_dtypes=(o3c.float32, o3c.float32, o3c.float32),
        attr_channels=((1), (1), (3)),
        voxel_size=voxel,
        block_resolution=meta["block_side"],
        block_count=100_000,
        device=device,
    )
    times = []
    for timed in (False, True):
        for (depth, color), extrinsic in zip(frames, extrinsics):
            started = time.perf_counter()
            blocks = grid.compute_unique_block_coordinates(
                depth, intrinsic, extrinsic, 1.0, depth_max, multiplier
            )
            grid.integrate(
                blocks, depth, color, intrinsic, intrinsic, extrinsic, 1.0, depth_max, multiplier
            )
            if timed:
                times.append((time.perf_counter() - started) * 1e3)
    return times, grid.hashmap().size()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--rooms", type=int, default=10)
    parser.add_argument("--every", type=int, default=4)
    parser.add_argument("--count", type=int, default=60)
    parser.add_argument("--frames-dir", type=Path, help="keep the exported frames here")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        out = args.frames_dir or Path(scratch)
        export_frames(out, args)
        rust = json.loads((out / "rust_times.json").read_text())
        threads = os.cpu_count() or 1
        o3d_ms, o3d_blocks = open3d_times(out, threads)
    rust_mean, o3d_mean = float(np.mean(rust)), float(np.mean(o3d_ms))
    print(f"{len(rust)} frames of sim house seed {args.seed} ({args.rooms} rooms), 640x480, {threads} cores")
    print(f"{'integrator':<34} {'mean ms':>8} {'p50 ms':>8} {'p95 ms':>8}")
    for name, values in (("grapheqa-mapping (Rust, rayon)", rust), ("Open3D VoxelBlockGrid (CPU)", o3d_ms)):
        print(f"{name:<34} {np.mean(values):8.2f} {np.median(values):8.2f} {np.percentile(values, 95):8.2f}")
    print(f"Open3D blocks: {o3d_blocks}")
    print(f"ratio Open3D / grapheqa-mapping: {o3d_mean / rust_mean:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
