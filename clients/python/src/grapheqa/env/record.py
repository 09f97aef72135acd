"""The reader of the project's frame-record format (written by one Rust writer,
services/core/src/record.rs; documented in docs/records.md): what an episode record keeps of
its frames and what `grapheqa sim render` writes.

A record is a directory holding `frames/NNNNN/`, one directory per frame in sequence order,
each with `frame.json` (sequence, index, timestampNs, planningSteps, floorZM when known,
worldFromCamera, agentPose, intrinsics of the recorded images, and the image files),
`rgb.png`, `depth.png` (16-bit grey, `depth.metresPerUnit` metres per unit) and
`segmentation.png` (16-bit grey values, each named by an entry of `segmentation.labels`).
"""

from __future__ import annotations

import dataclasses
import json
import pathlib

import numpy as np
from PIL import Image

from grapheqa.env.frame import Frame, FrameError, Intrinsics, Pose2D, pose_matrix, quaternion_to_rotation


@dataclasses.dataclass
class RecordedFrame:
    """A frame as its record keeps it, with where it sits in the record."""

    frame: Frame
    sequence: int
    #: The environment's `SensorFrame.index`.
    index: int
    #: Planning steps decided before the frame was taken (0 for a reset's frames).
    planning_steps: int
    #: World z of the floor the frame was taken on, metres; `None` when the recorder did not know.
    floor_z_m: float | None


def _file(directory: pathlib.Path, name: object, field: str) -> pathlib.Path:
    if not isinstance(name, str) or not name or name in (".", "..") or "/" in name or "\\" in name:
        raise FrameError(f"{directory}/frame.json: {field} {name!r} is not a file name in the frame's directory")
    path = directory / name
    if not path.is_file():
        raise FrameError(f"{path}: missing")
    return path


def _image(path: pathlib.Path, shape: tuple[int, int], grey16: bool) -> np.ndarray:
    with Image.open(path) as image:
        if grey16 and image.mode not in ("I;16", "I;16B", "I"):
            raise FrameError(f"{path}: expected a 16-bit grey PNG, got mode {image.mode}")
        array = np.asarray(image if grey16 else image.convert("RGB"))
    if array.shape[:2] != shape:
        raise FrameError(f"{path}: {array.shape[1]}x{array.shape[0]} pixels, frame.json says {shape[1]}x{shape[0]}")
    return array.astype(np.uint32) if grey16 else array


def read_frame(directory: pathlib.Path | str) -> RecordedFrame:
    """One `frames/NNNNN/` directory; raises `FrameError` naming the file and field that is wrong."""
    d = pathlib.Path(directory)
    meta_path = d / "frame.json"
    if not meta_path.is_file():
        raise FrameError(f"{meta_path}: missing")
    try:
        meta = json.loads(meta_path.read_text())
        shape = (int(meta["height"]), int(meta["width"]))
        pose = meta["worldFromCamera"]
        t, q = pose.get("translation", {}), pose.get("rotation", {})
        world_from_camera = pose_matrix(
            quaternion_to_rotation(*(float(q.get(c, 0.0)) for c in "wxyz")),
            [float(t.get(c, 0.0)) for c in "xyz"],
        )
        a = meta["agentPose"]
        agent = Pose2D(float(a["x"]), float(a["y"]), float(a["yawRad"]))
        k = meta["intrinsics"]
        intrinsics = Intrinsics(float(k["fx"]), float(k["fy"]), float(k["cx"]), float(k["cy"]))
        depth_file = meta["depth"]["file"]
        metres_per_unit = float(meta["depth"]["metresPerUnit"])
        segmentation = meta.get("segmentation")
        segmentation_file = None if segmentation is None else segmentation["file"]
        labels_table = [
            (int(e["value"]), int(e["instanceId"]), str(e["label"])) for e in (segmentation or {}).get("labels", [])
        ]
        floor = meta.get("floorZM")
        place = (int(meta["sequence"]), int(meta["index"]), int(meta.get("planningSteps", 0)))
        timestamp_ns = int(meta.get("timestampNs", 0))
        rgb_name = meta["rgb"]
    except (KeyError, TypeError, ValueError, AttributeError, json.JSONDecodeError) as e:
        raise FrameError(f"{meta_path}: {type(e).__name__}: {e}") from e
    if not metres_per_unit > 0:
        raise FrameError(f"{meta_path}: depth.metresPerUnit must be positive")
    rgb = _image(_file(d, rgb_name, "rgb"), shape, grey16=False)
    depth = _image(_file(d, depth_file, "depth.file"), shape, grey16=True)
    instance_ids, labels = None, {}
    if segmentation is not None:
        seg_path = _file(d, segmentation_file, "segmentation.file")
        values = _image(seg_path, shape, grey16=True)
        lookup = np.zeros(1 << 16, dtype=np.uint32)
        for value, instance_id, label in labels_table:
            if not 0 < value < 1 << 16 or lookup[value] or instance_id == 0:
                raise FrameError(f"{meta_path}: segmentation.labels: value {value} is 0, repeated or out of range")
            lookup[value] = instance_id
            labels[instance_id] = label
        instance_ids = lookup[values]
        unnamed = (values != 0) & (instance_ids == 0)
        if unnamed.any():
            y, x = np.argwhere(unnamed)[0]
            raise FrameError(f"{seg_path}: pixel ({x}, {y}) has value {values[y, x]}, which no label names")
    frame = Frame(
        rgb=rgb,
        depth_m=(depth.astype(np.float64) * metres_per_unit).astype(np.float32),
        instance_ids=instance_ids,
        labels=labels,
        world_from_camera=world_from_camera,
        intrinsics=intrinsics,
        agent_pose=agent,
        timestamp_ns=timestamp_ns,
    )
    sequence, index, planning_steps = place
    return RecordedFrame(frame, sequence, index, planning_steps, None if floor is None else float(floor))


def read_record(directory: pathlib.Path | str) -> list[RecordedFrame]:
    """Every frame of a record (an episode record or `grapheqa sim render --out DIR`), in
    sequence order; raises `FrameError` naming what is wrong."""
    frames = pathlib.Path(directory) / "frames"
    dirs = sorted(p for p in frames.iterdir() if p.is_dir()) if frames.is_dir() else []
    if not dirs:
        raise FrameError(f"{frames}: no recorded frames")
    recorded = [read_frame(d) for d in dirs]
    return sorted(recorded, key=lambda r: r.sequence)


def is_record(directory: pathlib.Path | str) -> bool:
    """Whether `directory` holds a frame record (a `frames/` directory)."""
    return (pathlib.Path(directory) / "frames").is_dir()
