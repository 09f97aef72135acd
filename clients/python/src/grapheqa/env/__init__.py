"""Environments written in Python, served as `grapheqa.v1.EnvironmentService`.

Write a class with `reset(spec) -> frames` and `execute(poses) -> frames` yielding `Frame`s of
numpy arrays; `serve(env, addr)` does the rest: sessions, streaming, encoding to the wire
format and validation. `ReplayEnvironment` serves a frame record (an episode record, `grapheqa
sim render` output; `read_record` reads one); `CameraEnvironment` serves a frame record or a
TUM-style RGB-D sequence (colour/depth PNGs and a poses file) without segmentation, for the
perception service; `HabitatEnvironment` bridges habitat-sim.
"""

from grapheqa.env.frame import Frame, FrameError, Intrinsics, Pose2D, pose_matrix
from grapheqa.env.server import (
    EnvironmentServer,
    FailedPrecondition,
    InvalidArgument,
    NotFound,
    PoseRefused,
    ResetSpec,
    serve,
)
from grapheqa.env.record import RecordedFrame, read_frame, read_record
from grapheqa.env.replay import ReplayEnvironment
from grapheqa.env.habitat import HabitatEnvironment
from grapheqa.env.camera import CameraEnvironment

__all__ = [
    "CameraEnvironment",
    "EnvironmentServer",
    "FailedPrecondition",
    "Frame",
    "FrameError",
    "HabitatEnvironment",
    "Intrinsics",
    "InvalidArgument",
    "NotFound",
    "Pose2D",
    "PoseRefused",
    "RecordedFrame",
    "ReplayEnvironment",
    "ResetSpec",
    "pose_matrix",
    "read_frame",
    "read_record",
    "serve",
]
