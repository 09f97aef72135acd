"""`HabitatEnvironment`: habitat-sim (HM-EQA / OpenEQA scenes) as an EnvironmentService.

The bridge is thin on purpose: habitat-sim is imported only when a scene is loaded, and
everything that can be got wrong without it (the frame conventions, the annotation mapping,
the start poses, scene names, the step check) is a plain function here, tested without Habitat.

Frames: Habitat's world is y up with the agent facing -z at angle 0; ours is z up (x = x,
y = -z_habitat, z = y_habitat) with yaw about +z from +x, so yaw = angle + pi/2 (the Rust side's
`StartPose::base_pose` in services/sim/src/dataset.rs). Heights are kept: world z is Habitat's
y, so a start on an upper floor streams frames at that floor's height, and the session's
`floor_z_m` (the snapped start's height) tells mapping which storey it maps. Habitat's sensors
use the OpenGL camera frame (x right, y up, z backward); ours is optical (x right, y down,
z forward).
"""

from __future__ import annotations

import csv
import dataclasses
import math
import pathlib
import pickle
import random
import re
import zlib
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence

import numpy as np

from grapheqa.env.frame import Frame, Intrinsics, Pose2D, pose_matrix, quaternion_to_rotation
from grapheqa.env.server import FailedPrecondition, InvalidArgument, NotFound, PoseRefused, ResetSpec

#: The paper's sensor setup (appendix): 640x480, HFOV 120 degrees, 1.5 m up, tilted 30 down.
WIDTH_PX = 640
HEIGHT_PX = 480
HFOV_DEG = 120.0
CAMERA_HEIGHT_M = 1.5
CAMERA_TILT_DEG = -30.0

#: A step must end this close to its pose, horizontally, or the pose is refused: Habitat's
#: `try_step_no_sliding` stops where the straight segment leaves the navmesh.
STEP_TOLERANCE_M = 0.05
#: The navmesh point a start snaps to must be this close to the start's height; further is
#: another floor (storeys are about 3 m apart), and the start is refused.
SNAP_HEIGHT_TOLERANCE_M = 0.5

#: Points: ours_from_habitat (x = x, y = -z, z = y); a proper rotation.
WORLD_FROM_HABITAT = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
#: Habitat's OpenGL sensor frame from our optical camera frame.
GL_FROM_OPTICAL = np.diag([1.0, -1.0, -1.0])

#: HM3D categories that are not objects: their pixels become unlabelled (id 0).
UNLABELLED_CATEGORIES = frozenset({"", "unknown", "object", "misc", "void", "objects"})

#: HM3D's scene directories: `<5-digit HM3D index>-<11-character scene hash>` (HM-EQA's names).
HM3D_SCENE = re.compile(r"^\d{5}-([A-Za-z0-9]{11})$")
#: OpenEQA's HM3D episode names: `<3-digit OpenEQA episode index>-hm3d-<scene hash>`. The index
#: is OpenEQA's own, not HM3D's (episode 000-hm3d-BFRyYbPCCPE is HM3D val scene
#: 00826-BFRyYbPCCPE), so a scene is found by its hash.
OPEN_EQA_EPISODE = re.compile(r"^\d{3}-hm3d-([A-Za-z0-9]{11})$")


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


def habitat_heading(w: float, x: float, y: float, z: float) -> float:
    """The heading angle about +y of an agent rotation: where it turns the forward -z."""
    forward = quaternion_to_rotation(w, x, y, z) @ [0.0, 0.0, -1.0]
    return wrap_angle(math.atan2(-forward[0], -forward[2]))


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


def vector3(v: Sequence[float]) -> np.ndarray:
    """A Habitat point (numpy or magnum Vector3) as a float numpy array."""
    return np.array([float(v[0]), float(v[1]), float(v[2])])


def walk(
    start: Sequence[float],
    poses: Iterable[Pose2D],
    try_step: Callable[[np.ndarray, np.ndarray], Sequence[float]],
) -> list[np.ndarray]:
    """The Habitat position of every pose, each reached by a straight step from the one before
    (the first from `start`), at the navmesh's height where the step ends.

    `try_step(a, b)` is habitat-sim's `pathfinder.try_step_no_sliding`: the point nearest `b`
    reachable from `a` along the straight segment. A pose whose step ends further than
    `STEP_TOLERANCE_M` from it is refused (`PoseRefused`), so a step through a wall is refused
    even when both of its ends are navigable. Nothing moves: the caller renders afterwards.
    """
    here = vector3(start)
    positions = []
    for i, pose in enumerate(poses):
        target = np.array([pose.x, here[1], -pose.y])
        end = vector3(try_step(here, target))
        if not np.isfinite(end).all():
            raise PoseRefused(i, f"({pose.x:.2f}, {pose.y:.2f}) is not on the navmesh")
        missed = math.hypot(end[0] - target[0], end[2] - target[2])
        if missed > STEP_TOLERANCE_M:
            walked = math.hypot(end[0] - here[0], end[2] - here[2])
            raise PoseRefused(
                i,
                f"the straight step from ({here[0]:.2f}, {-here[2]:.2f}) to ({pose.x:.2f}, "
                f"{pose.y:.2f}) leaves the navmesh after {walked:.2f} m",
            )
        here = np.array([target[0], end[1], target[2]])
        positions.append(here)
    return positions


def same_pose(a: Pose2D, b: Pose2D) -> bool:
    """Within a millimetre and a milliradian: a dataset's start sent back as a request (the
    orchestrator's poses are f32)."""
    turn = abs(math.remainder(a.yaw_rad - b.yaw_rad, math.tau))
    return math.hypot(a.x - b.x, a.y - b.y) < 1e-3 and turn < 1e-3


@dataclasses.dataclass(frozen=True)
class HabitatStart:
    """A start in Habitat's frame: the agent's position on its floor (y up), its heading about
    +y, and where the start came from (recorded with the session)."""

    position: tuple[float, float, float]
    angle_rad: float
    source: str

    @property
    def base_pose(self) -> Pose2D:
        return base_pose_from_habitat(self.position, self.angle_rad)


def read_start_poses(path: pathlib.Path | str) -> dict[str, HabitatStart]:
    """`scene_init_poses.csv` (scene_floor,init_x,init_y,init_z,init_angle; Habitat frame) as
    starts keyed by scene_floor, heights kept."""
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
            poses[row["scene_floor"]] = HabitatStart(
                (x, y, z), angle, f"HM-EQA start pose {row['scene_floor']}"
            )
    return poses


def scene_hash(scene_id: str) -> str:
    """The HM3D scene hash of an HM3D directory name (`00826-BFRyYbPCCPE`) or of an OpenEQA
    episode name (`000-hm3d-BFRyYbPCCPE`); `InvalidArgument` for anything else."""
    match = HM3D_SCENE.match(scene_id) or OPEN_EQA_EPISODE.match(scene_id)
    if match is None:
        raise InvalidArgument(
            f"scene_id {scene_id!r}: expected an HM3D scene (00826-BFRyYbPCCPE) or an OpenEQA "
            "episode (000-hm3d-BFRyYbPCCPE)"
        )
    return match.group(1)


def resolve_scene(scenes_dir: pathlib.Path, scene_id: str) -> pathlib.Path:
    """The `.basis.glb` of a scene: `<scenes_dir>/<NNNNN>-<hash>/<hash>.basis.glb`, HM3D's
    layout, found by the scene's hash (OpenEQA's episode index is not HM3D's)."""
    digest = scene_hash(scene_id)
    found = sorted(scenes_dir.glob(f"*-{digest}/{digest}.basis.glb"))
    found = [path for path in found if HM3D_SCENE.match(path.parent.name)]
    if len(found) != 1:
        what = "no" if not found else f"{len(found)} scenes:"
        listed = ", ".join(str(p) for p in found)
        raise NotFound(
            f"scene_id {scene_id!r}: {what} {scenes_dir}/*-{digest}/{digest}.basis.glb {listed}"
        )
    return found[0]


def open_eqa_first_pose(episode_dir: pathlib.Path) -> HabitatStart:
    """The first pose of an OpenEQA HM3D episode history: the agent state in the first
    (sorted) `*.pkl` of its directory, as OpenEQA's `open-eqa-hm3d-states-v0` download holds
    them (pickled `habitat_sim` agent states; loading them needs habitat-sim, as the bridge
    does anyway). Only for the user's own downloaded data: pickle runs what it loads."""
    files = sorted(episode_dir.glob("*.pkl"))
    if not files:
        raise NotFound(f"no {episode_dir}/*.pkl (OpenEQA's episode states)")
    with open(files[0], "rb") as f:
        data = pickle.load(f)  # noqa: S301 - the user's own OpenEQA download
    state = data.get("agent_state") if isinstance(data, dict) else None
    if state is None:
        raise ValueError(f"{files[0]}: no agent_state")
    position = vector3(state.position)
    q = state.rotation
    angle = habitat_heading(float(q.w), float(q.x), float(q.y), float(q.z))
    if not (np.isfinite(position).all() and math.isfinite(angle)):
        raise ValueError(f"{files[0]}: agent_state is not finite")
    return HabitatStart(
        tuple(position), angle, f"OpenEQA episode history {episode_dir.name}/{files[0].name}"
    )


def seeded_start(pathfinder, scene_id: str, seed: int) -> HabitatStart:
    """A navigable start drawn by Habitat's pathfinder from a seed fixed by `seed` and the
    scene id, so a rerun starts at the same place."""
    scene_seed = (seed * 1_000_003 + zlib.crc32(scene_id.encode())) % (1 << 31)
    pathfinder.seed(scene_seed)
    position = vector3(pathfinder.get_random_navigable_point())
    if not np.isfinite(position).all():
        raise FailedPrecondition(f"scene_id {scene_id!r}: the navmesh has no navigable point")
    angle = random.Random(scene_seed).uniform(-math.pi, math.pi)
    return HabitatStart(tuple(position), angle, f"seeded navigable point (seed {scene_seed})")


class HabitatEnvironment:
    """One habitat-sim instance: `serve(HabitatEnvironment(...))` (one session at a time).

    `scenes_dir` holds HM3D scenes as `<NNNNN>-<hash>/<hash>.basis.glb` (HM3D's layout: `train`
    for HM-EQA, `val` for OpenEQA); `scene_dataset_config` the
    `hm3d_annotated_basis.scene_dataset_config.json` that brings the semantic annotations;
    `start_poses_csv` HM-EQA's `scene_init_poses.csv`; `open_eqa_episodes_dir` OpenEQA's
    `data/frames/hm3d-v0` with its episode states. Reset asks for `scene_id` "<scene>" with
    `floor` (HM-EQA), or an OpenEQA episode name. The start is, in order: the request's pose
    at the height of that scene and floor's known start; the CSV's row "<scene>_<floor>"; the
    OpenEQA episode's first pose; else a seeded navigable point. It snaps to the navmesh from
    its own height, and `floor_z_m` and `start_source` say where the session stands.
    """

    def __init__(
        self,
        scenes_dir: pathlib.Path | str,
        scene_dataset_config: pathlib.Path | str,
        start_poses_csv: pathlib.Path | str | None = None,
        look_around_frames: int = 12,
        open_eqa_episodes_dir: pathlib.Path | str | None = None,
        start_seed: int = 0,
    ) -> None:
        self.scenes_dir = pathlib.Path(scenes_dir)
        self.scene_dataset_config = str(scene_dataset_config)
        self.start_poses = read_start_poses(start_poses_csv) if start_poses_csv else {}
        self.look_around_frames = look_around_frames
        self.open_eqa_episodes_dir = (
            pathlib.Path(open_eqa_episodes_dir) if open_eqa_episodes_dir else None
        )
        self.start_seed = start_seed
        self.intrinsics = Intrinsics.from_hfov(WIDTH_PX, HEIGHT_PX, math.radians(HFOV_DEG))
        self._sim = None
        self._labels: dict[int, str] = {}
        #: The agent's Habitat position (on the navmesh) after the last frame.
        self._position: np.ndarray | None = None
        #: World z of the floor the session started on (Habitat's y of the snapped start).
        self.floor_z_m: float | None = None
        #: Where the session's start came from.
        self.start_source: str | None = None

    def known_start(self, scene_id: str, floor: int) -> HabitatStart | None:
        """The dataset's start for a scene and floor: HM-EQA's CSV row, else the OpenEQA
        episode's first pose when the episode data is given."""
        row = self.start_poses.get(f"{scene_id}_{floor}")
        if row is not None:
            return row
        if self.open_eqa_episodes_dir is not None and OPEN_EQA_EPISODE.match(scene_id):
            return open_eqa_first_pose(self.open_eqa_episodes_dir / scene_id)
        return None

    def reset(self, spec: ResetSpec) -> Iterator[Frame]:
        if not spec.scene_id:
            raise InvalidArgument("scene: a Habitat bridge needs scene_id (an HM3D scene)")
        glb = resolve_scene(self.scenes_dir, spec.scene_id)
        known = self.known_start(spec.scene_id, spec.floor)
        start = known
        echoed = known is not None and spec.start_pose is not None and same_pose(
            spec.start_pose, known.base_pose
        )
        if spec.start_pose is not None and not echoed:
            if known is None:
                raise InvalidArgument(
                    f"start_pose: no start height for scene {spec.scene_id} floor {spec.floor} "
                    f"(no row {spec.scene_id}_{spec.floor} in the start poses and no OpenEQA "
                    "episode data); leave start_pose unset for a seeded navigable start"
                )
            position, angle = habitat_from_base_pose(spec.start_pose, known.position[1])
            start = HabitatStart(
                tuple(position), angle, f"request pose at the height of the {known.source}"
            )
        self._load(glb)
        if start is None:
            start = seeded_start(self._sim.pathfinder, spec.scene_id, self.start_seed)
        snapped = vector3(self._sim.pathfinder.snap_point(np.asarray(start.position)))
        if not np.isfinite(snapped).all():
            raise InvalidArgument(f"start_pose: no navmesh near {start.source}")
        if abs(snapped[1] - start.position[1]) > SNAP_HEIGHT_TOLERANCE_M:
            raise InvalidArgument(
                f"start_pose: the navmesh nearest the {start.source} at height "
                f"{start.position[1]:.2f} m is at {snapped[1]:.2f} m, another floor"
            )
        self._position = snapped
        self.floor_z_m = float(snapped[1])
        self.start_source = start.source
        turns = spec.look_around_frames or self.look_around_frames
        for i in range(turns):
            yield self._observe(snapped, start.angle_rad + math.tau * i / turns)

    def execute(self, poses: list[Pose2D]) -> Iterator[Frame]:
        if self._sim is None or self._position is None:
            raise FailedPrecondition("no scene loaded: reset first")
        positions = walk(self._position, poses, self._sim.pathfinder.try_step_no_sliding)
        for pose, position in zip(poses, positions):
            self._position = position
            yield self._observe(position, habitat_from_base_pose(pose, 0.0)[1])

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

    def _observe(self, position: np.ndarray, angle_rad: float) -> Frame:
        import habitat_sim
        import quaternion  # numpy-quaternion, which habitat-sim depends on

        state = habitat_sim.AgentState()
        state.position = np.asarray(position, dtype=np.float64)
        w, x, y, z = habitat_yaw_quaternion(wrap_angle(angle_rad))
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
            agent_pose=base_pose_from_habitat(position, angle_rad),
        )
