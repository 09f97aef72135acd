"""`CameraEnvironment`: a recorded RGB-D camera sequence served without segmentation, so the
whole stack runs on captured data with the perception service in the loop.

It reads two layouts. A frame record (`grapheqa.env.record`, docs/records.md: an episode
record, a robot's run, `grapheqa sim render` output) is served with its segmentation dropped,
as a camera without a semantic sensor would give it. The other is the public layout real
datasets come in, TUM RGB-D and Replica-style captures (and what `grapheqa sim capture`
writes):

    rgb/<name>.png       colour, 8-bit RGB
    depth/<name>.png     16-bit depth along the optical axis, `depth_scale` units per metre,
                         0 = no measurement (TUM: 5000, `grapheqa sim capture`: 1000)
    poses.txt            one line per frame: `timestamp tx ty tz qx qy qz qw`, camera-to-world
                         (TUM's groundtruth.txt format; `#` lines are comments)
    camera.json          {"intrinsics": {"fx", "fy", "cx", "cy"}, "depth_scale": ...}

Colour and depth images are paired by name in name order, and each with the pose whose
timestamp is nearest its name's number (TUM names images by timestamp; a capture that names
them 000000, 000001, ... lists its poses in the same order). Poses must be in the optical
convention (x right, y down, z forward) in a z-up world in metres, as the services take them;
a y-up capture needs its poses rotated first. The base pose of a frame is the floor point
under the camera facing along its optical axis. A directory with a `frames/` directory is read
as a frame record, any other as this layout.

`reset` streams the whole sequence. A recording cannot move, so `execute` answers each
requested pose with the recorded view nearest to it (position, and heading weighted as in
`ReplayEnvironment`); the agent's recorded poses, not the requested ones, are reported.
"""

from __future__ import annotations

import dataclasses
import json
import math
import pathlib
from collections.abc import Iterator

import numpy as np
from PIL import Image

from grapheqa.env.frame import Frame, FrameError, Intrinsics, Pose2D, quaternion_to_rotation
from grapheqa.env.record import is_record, read_record
from grapheqa.env.replay import pose_distance
from grapheqa.env.server import ResetSpec


def _read_poses(path: pathlib.Path) -> np.ndarray:
    rows = []
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        try:
            values = [float(v) for v in line.split()]
        except ValueError as e:
            raise FrameError(f"{path}:{number}: {e}") from e
        if len(values) != 8:
            raise FrameError(f"{path}:{number}: expected `timestamp tx ty tz qx qy qz qw`")
        rows.append(values)
    if not rows:
        raise FrameError(f"{path}: no poses")
    return np.asarray(rows, dtype=np.float64)


def _stamp(name: str, index: int) -> float:
    try:
        return float(pathlib.Path(name).stem)
    except ValueError:
        return float(index)


def _read_tum(root: pathlib.Path) -> list[Frame]:
    """The frames of a TUM-style directory, in name order."""
    for name in ("rgb", "depth", "poses.txt", "camera.json"):
        if not (root / name).exists():
            raise FrameError(f"{root / name}: missing")
    try:
        camera = json.loads((root / "camera.json").read_text())
        k = camera["intrinsics"]
        intrinsics = Intrinsics(float(k["fx"]), float(k["fy"]), float(k["cx"]), float(k["cy"]))
        depth_scale = float(camera["depth_scale"])
    except (KeyError, TypeError, ValueError, json.JSONDecodeError) as e:
        raise FrameError(f"{root}/camera.json: {type(e).__name__}: {e}") from e
    if not depth_scale > 0:
        raise FrameError(f"{root}/camera.json: depth_scale must be positive")
    colour = sorted((root / "rgb").glob("*.png"))
    depth = sorted((root / "depth").glob("*.png"))
    if not colour or len(colour) != len(depth):
        raise FrameError(f"{root}: {len(colour)} colour and {len(depth)} depth images")
    poses = _read_poses(root / "poses.txt")
    frames = []
    for index, (rgb_path, depth_path) in enumerate(zip(colour, depth)):
        stamp = _stamp(rgb_path.name, index)
        row = poses[int(np.argmin(np.abs(poses[:, 0] - stamp)))]
        tx, ty, tz, qx, qy, qz, qw = row[1:]
        world_from_camera = np.eye(4)
        world_from_camera[:3, :3] = quaternion_to_rotation(qw, qx, qy, qz)
        world_from_camera[:3, 3] = (tx, ty, tz)
        rgb = np.asarray(Image.open(rgb_path).convert("RGB"))
        depth_image = np.asarray(Image.open(depth_path))
        if depth_image.ndim != 2 or depth_image.dtype not in (np.uint16, np.int32):
            raise FrameError(f"{depth_path}: expected a 16-bit grey depth image")
        if depth_image.shape != rgb.shape[:2]:
            raise FrameError(f"{depth_path}: {depth_image.shape} pixels, {rgb_path.name} has {rgb.shape[:2]}")
        forward = world_from_camera[:3, 2]
        frames.append(
            Frame(
                rgb=rgb,
                depth_m=depth_image.astype(np.float32) / np.float32(depth_scale),
                instance_ids=None,
                labels={},
                world_from_camera=world_from_camera,
                intrinsics=intrinsics,
                agent_pose=Pose2D(float(tx), float(ty), math.atan2(forward[1], forward[0])),
            )
        )
    return frames


class CameraEnvironment:
    """Serves a frame record or a TUM-style camera directory (see the module doc); one
    instance per directory."""

    def __init__(self, directory: pathlib.Path | str) -> None:
        root = pathlib.Path(directory)
        #: World z of the floor (metres) when a frame record knows it, sent with every reset.
        self.floor_z_m: float | None = None
        if is_record(root):
            recorded = read_record(root)
            self.floor_z_m = next((r.floor_z_m for r in recorded if r.floor_z_m is not None), None)
            frames = [dataclasses.replace(r.frame, instance_ids=None, labels={}) for r in recorded]
        else:
            frames = _read_tum(root)
        #: Decoded once: a recording is served many times.
        self.frames: list[Frame] = frames

    def reset(self, spec: ResetSpec) -> Iterator[Frame]:
        """The whole sequence; the scene and start pose asked for are the recorded ones."""
        yield from self.frames

    def execute(self, poses: list[Pose2D]) -> Iterator[Frame]:
        for pose in poses:
            yield min(self.frames, key=lambda f: pose_distance(f.agent_pose, pose))
