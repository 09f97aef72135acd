"""`HabitatEnvironment`: habitat-sim (HM-EQA / OpenEQA scenes) as an EnvironmentService.

The bridge is thin on purpose: habitat-sim is imported only when a scene is loaded, and
everything that can be got wrong without it (the frame conventions, the annotation mapping,
the start poses) is a plain-numpy function here, tested without Habitat.

Frames: Habitat's world is y up with the agent facing -z at angle 0; ours is z up (x = x,
y = -z_habitat, z = y_habitat) with yaw about +z from +x, so yaw = angle + pi/2 (the Rust side's
`StartPose::base_pose` in services/sim/src/dataset.rs). Habitat's sensors use the OpenGL camera
frame (x right, y up, z backward); ours is optical (x right, y down, z forward).
"""

from __future__ import annotations

import csv
import math
import pathlib
from collections.abc import Callable, Iterable, Iterator, Mapping

import numpy as np

from grapheqa.env.frame import Frame, Intrinsics, Pose2D, pose_matrix, quaternion_to_rotation
from grapheqa.env.server import FailedPrecondition, InvalidArgument, NotFound, PoseRefused, ResetSpec

#: The paper's sensor setup (appendix): 640x480, HFOV 120 degrees, 1.5 m up, tilted 30 down.
WIDTH_PX = 640
HEIGHT_PX = 480
HFOV_DEG = 120.0
CAMERA_HEIGHT_M = 1.5
CAMERA_TILT_DEG = -30.0

#: Points: ours_from_habitat (x = x, y = -z, z = y); a proper rotation.
WORLD_FROM_HABITAT = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
#: Habitat's OpenGL sensor frame from our optical camera frame.
GL_FROM_OPTICAL = np.diag([1.0, -1.0, -1.0])

#: HM3D categories that are not objects: their pixels become unlabelled (id 0).
UNLABELLED_CATEGORIES = frozenset({"", "unknown", "object", "misc", "void", "objects"})


def wrap_angle(rad: float) -> float:
    """An angle in (-pi, pi]."""
    wrapped = math.remainder(rad, math.tau)
    return math.pi if wrapped == -math.pi else wrapped


def base_pose_from_habitat(position: Iterable[float], angle_rad: float) -> Pose2D:
    """Our base pose from a Habitat agent position (y up) and heading angle about +y."""
    x, _, z = (float(v) for v in position)
    return Pose2D(x=x, y=-z, yaw_rad=wrap_angle(angle_rad + math.pi / 2))


def habitat_from_base_pose(pose: Pose2D, floor_height_m: float) -> tuple[np.ndarray, float]:
    """(Habitat agent position, heading angle about +y) for our base pose on a floor."""
    return (
        np.array([pose.x, floor_height_m, -pose.y]),
        wrap_angle(pose.yaw_rad - math.pi / 2),
    )


def habitat_yaw_quaternion(angle_rad: float) -> tuple[float, float, float, float]:
    """(w, x, y, z) of a rotation by `angle_rad` about Habitat's +y (the agent's heading)."""
    return (math.cos(angle_rad / 2), 0.0, math.sin(angle_rad / 2), 0.0)


def world_from_camera(
    sensor_position: Iterable[float], sensor_rotation_wxyz: Iterable[float]
) -> np.ndarray:
    """Our 4x4 world_from_camera (z-up world, optical camera) from a Habitat sensor state."""
    w, x, y, z = (float(v) for v in sensor_rotation_wxyz)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    habitat_from_gl = quaternion_to_rotation(w / n, x / n, y / n, z / n)
    rotation = WORLD_FROM_HABITAT @ habitat_from_gl @ GL_FROM_OPTICAL
    translation = WORLD_FROM_HABITAT @ np.asarray(list(sensor_position), dtype=np.float64)
    return pose_matrix(rotation, translation)


def annotation_labels(objects: Iterable[tuple[int, str]]) -> dict[int, str]:
    """Instance id -> label from HM3D semantic annotations, as (semantic_id, category name).

    Labels are lower case and trimmed (the system's HM3D-style labels); ids 0 and objects of
    non-object categories are left out, so their pixels read as unlabelled.
    """
    labels: dict[int, str] = {}
    for semantic_id, category in objects:
        label = " ".join(str(category).replace("_", " ").lower().split())
        if int(semantic_id) > 0 and label not in UNLABELLED_CATEGORIES:
            labels[int(semantic_id)] = label
    return labels


def instance_image(semantic: np.ndarray, labels: Mapping[int, str]) -> np.ndarray:
    """Habitat's semantic observation as our u32 instance ids: unlabelled ids become 0."""
    ids = np.asarray(semantic)
    if ids.ndim == 3 and ids.shape[2] == 1:
        ids = ids[..., 0]
    ids = ids.astype(np.uint32)
    known = np.fromiter(labels.keys(), dtype=np.uint32, count=len(labels))
    return np.where(np.isin(ids, known), ids, np.uint32(0))


def check_navigable(
    poses: Iterable[Pose2D], floor_height_m: float, is_navigable: Callable[[np.ndarray], bool]
) -> None:
    """Refuses the first pose whose Habitat position on the floor is not navigable (habitat-sim's
    `pathfinder.is_navigable`), before anything moves."""
    for i, pose in enumerate(poses):
        position, _ = habitat_from_base_pose(pose, floor_height_m)
        if not is_navigable(position):
            raise PoseRefused(i, f"({pose.x:.2f}, {pose.y:.2f}) is not navigable")


def read_start_poses(path: pathlib.Path | str) -> dict[str, Pose2D]:
    """`scene_init_poses.csv` (scene_floor,init_x,init_y,init_z,init_angle; Habitat frame) as
    base poses keyed by scene_floor."""
    poses = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        expected = ["scene_floor", "init_x", "init_y", "init_z", "init_angle"]
        if reader.fieldnames != expected:
            raise ValueError(f"{path}: header {reader.fieldnames}, expected {expected}")
        for line, row in enumerate(reader, start=2):
            try:
                x, y, z, angle = (float(row[k]) for k in expected[1:])
            except (TypeError, ValueError) as e:
                raise ValueError(f"{path} line {line}: {e}") from e
            if not all(math.isfinite(v) for v in (x, y, z, angle)):
                raise ValueError(f"{path} line {line}: not finite")
            poses[row["scene_floor"]] = base_pose_from_habitat((x, y, z), angle)
    return poses


class HabitatEnvironment:
    """One habitat-sim instance: `serve(HabitatEnvironment(...))` (one session at a time).

    `scenes_dir` holds HM3D scenes as `<scene>/<scene[6:]>.basis.glb` (the HM-EQA layout);
    `scene_dataset_config` the `hm3d_annotated_basis.scene_dataset_config.json` that brings the
    semantic annotations; `start_poses_csv` HM-EQA's `scene_init_poses.csv`. Reset asks for
    `scene_id` "<scene>" with `floor`; the start pose is the request's, or the CSV's row
    "<scene>_<floor>".
    """

    def __init__(
        self,
        scenes_dir: pathlib.Path | str,
        scene_dataset_config: pathlib.Path | str,
        start_poses_csv: pathlib.Path | str | None = None,
        look_around_frames: int = 12,
    ) -> None:
        self.scenes_dir = pathlib.Path(scenes_dir)
        self.scene_dataset_config = str(scene_dataset_config)
        self.start_poses = read_start_poses(start_poses_csv) if start_poses_csv else {}
        self.look_around_frames = look_around_frames
        self.intrinsics = Intrinsics.from_hfov(WIDTH_PX, HEIGHT_PX, math.radians(HFOV_DEG))
        self._sim = None
        self._labels: dict[int, str] = {}
        self._floor_height_m = 0.0

    def reset(self, spec: ResetSpec) -> Iterator[Frame]:
        if not spec.scene_id:
            raise InvalidArgument("scene: a Habitat bridge needs scene_id (an HM3D scene)")
        glb = self.scenes_dir / spec.scene_id / f"{spec.scene_id[6:]}.basis.glb"
        if not glb.is_file():
            raise NotFound(f"scene_id {spec.scene_id!r}: no {glb}")
        start = spec.start_pose or self.start_poses.get(f"{spec.scene_id}_{spec.floor}")
        if start is None:
            raise InvalidArgument(
                f"start_pose: unset and no row {spec.scene_id}_{spec.floor} in the start poses"
            )
        self._load(glb)
        self._floor_height_m = float(self._sim.pathfinder.snap_point(
            habitat_from_base_pose(start, 0.0)[0]
        )[1])
        turns = spec.look_around_frames or self.look_around_frames
        for i in range(turns):
            yaw = start.yaw_rad + math.tau * i / turns
            yield self._observe(Pose2D(start.x, start.y, wrap_angle(yaw)))

    def execute(self, poses: list[Pose2D]) -> Iterator[Frame]:
        if self._sim is None:
            raise FailedPrecondition("no scene loaded: reset first")
        check_navigable(poses, self._floor_height_m, self._sim.pathfinder.is_navigable)
        for pose in poses:
            yield self._observe(pose)

    def close(self) -> None:
        if self._sim is not None:
            self._sim.close()
            self._sim = None

    def _load(self, glb: pathlib.Path) -> None:
        import habitat_sim  # lazily: habitat-sim is installed only where Habitat runs

        self.close()
        backend = habitat_sim.SimulatorConfiguration()
        backend.scene_id = str(glb)
        backend.scene_dataset_config_file = self.scene_dataset_config
        backend.enable_physics = False
        sensors = []
        for uuid, kind in (
            ("rgb", habitat_sim.SensorType.COLOR),
            ("depth", habitat_sim.SensorType.DEPTH),
            ("semantic", habitat_sim.SensorType.SEMANTIC),
        ):
            spec = habitat_sim.CameraSensorSpec()
            spec.uuid = uuid
            spec.sensor_type = kind
            spec.resolution = [HEIGHT_PX, WIDTH_PX]
            spec.hfov = HFOV_DEG
            spec.position = [0.0, CAMERA_HEIGHT_M, 0.0]
            spec.orientation = [math.radians(CAMERA_TILT_DEG), 0.0, 0.0]
            sensors.append(spec)
        agent = habitat_sim.agent.AgentConfiguration(sensor_specifications=sensors)
        self._sim = habitat_sim.Simulator(habitat_sim.Configuration(backend, [agent]))
        navmesh = glb.with_suffix(".navmesh")
        if navmesh.is_file():
            self._sim.pathfinder.load_nav_mesh(str(navmesh))
        self._labels = annotation_labels(
            (obj.semantic_id, obj.category.name() if obj.category else "")
            for obj in self._sim.semantic_scene.objects
            if obj is not None
        )

    def _observe(self, pose: Pose2D) -> Frame:
        import habitat_sim
        import quaternion  # numpy-quaternion, which habitat-sim depends on

        position, angle = habitat_from_base_pose(pose, self._floor_height_m)
        state = habitat_sim.AgentState()
        state.position = position
        w, x, y, z = habitat_yaw_quaternion(angle)
        state.rotation = quaternion.quaternion(w, x, y, z)
        agent = self._sim.get_agent(0)
        agent.set_state(state)
        observations = self._sim.get_sensor_observations()
        sensor = agent.get_state().sensor_states["rgb"]
        q = sensor.rotation
        return Frame(
            rgb=np.ascontiguousarray(observations["rgb"][..., :3]),
            depth_m=np.asarray(observations["depth"], dtype=np.float32),
            instance_ids=instance_image(observations["semantic"], self._labels),
            labels=self._labels,
            world_from_camera=world_from_camera(sensor.position, (q.w, q.x, q.y, q.z)),
            intrinsics=self.intrinsics,
            agent_pose=pose,
        )
