"""The orchestrator from Python: `Client.ask` runs one episode, `Client.episodes` streams it.

Events are typed dataclasses made from `RunEpisodeResponse`; every event carries the episode id
and the server's timestamp. A stream ends with exactly one `Finished` or `Failed`. A `Failed`
carries the failed stage's gRPC code and typed detail (`reason`, `metadata`) as values, so a
caller tells a refused pose from a lost session without reading the message.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator, Mapping, Sequence
from typing import Union

import grpc

from grapheqa._proto.grapheqa.v1 import (
    environment_pb2,
    geometry_pb2,
    orchestrator_pb2,
    orchestrator_pb2_grpc,
)
from grapheqa.security import Security


@dataclasses.dataclass(frozen=True)
class StageLatency:
    stage: str
    total_ms: float
    calls: int


@dataclasses.dataclass(frozen=True)
class EpisodeResult:
    """What an episode reached (the final result, or the partial one of a failure)."""

    answer: str
    confident: bool
    planning_steps: int
    trajectory_length_m: float
    prompt_tokens: int
    completion_tokens: int
    latencies: tuple[StageLatency, ...]
    #: Whether the answer matched the answer key; None when no key was given.
    success: bool | None

    @classmethod
    def from_proto(cls, r: orchestrator_pb2.EpisodeResult) -> EpisodeResult:
        return cls(
            answer=r.answer,
            confident=r.confident,
            planning_steps=r.planning_steps,
            trajectory_length_m=r.trajectory_length_m,
            prompt_tokens=r.prompt_tokens,
            completion_tokens=r.completion_tokens,
            latencies=tuple(StageLatency(x.stage, x.total_ms, x.calls) for x in r.latencies),
            success=r.success if r.HasField("success") else None,
        )


@dataclasses.dataclass(frozen=True)
class StepStarted:
    episode_id: str
    timestamp_ns: int
    step: int


@dataclasses.dataclass(frozen=True)
class MapUpdated:
    episode_id: str
    timestamp_ns: int
    step: int
    blocks: int
    objects: int
    regions: int
    rooms: int
    frontiers: int


@dataclasses.dataclass(frozen=True)
class PlannerDecided:
    episode_id: str
    timestamp_ns: int
    step: int
    answer: str
    confidence_level: float
    is_confident: bool
    explanation_answer: str
    #: The first planned step: ("object", room_id, object_id), ("frontier", frontier_id) or None.
    next_step: tuple[str, ...] | None
    #: The agent's room when the decision was made ("" when unknown).
    agent_room_id: str
    prompt_tokens: int
    completion_tokens: int
    model: str


@dataclasses.dataclass(frozen=True)
class TrajectoryExecuted:
    episode_id: str
    timestamp_ns: int
    step: int
    target_id: str
    frames: int
    length_m: float


@dataclasses.dataclass(frozen=True)
class Finished:
    episode_id: str
    timestamp_ns: int
    result: EpisodeResult


#: The `ErrorInfo.domain` of the details grapheqa services send.
ERROR_DOMAIN = "grapheqa.v1"

_STATUS_CODES = {code.value[0]: code for code in grpc.StatusCode}


@dataclasses.dataclass(frozen=True)
class Failed:
    episode_id: str
    timestamp_ns: int
    #: "environment", "perception", "mapping", "memory", "planner", "path" or "record".
    stage: str
    #: For people: the code and the failed service's message. Programs read `code`/`reason`.
    message: str
    partial: EpisodeResult
    #: The gRPC code the failed stage's service returned (`grpc.StatusCode.INVALID_ARGUMENT`,
    #: `NOT_FOUND`, `UNAVAILABLE`, `DEADLINE_EXCEEDED`...); None from an orchestrator that
    #: predates `EpisodeFailed.error`.
    code: grpc.StatusCode | None = None
    #: Its typed detail, the `google.rpc.ErrorInfo` reason: "POSE_REFUSED", "SESSION_NOT_FOUND",
    #: "INVALID_FIELD", "NODE_NOT_FOUND" or "TOO_MANY_SESSIONS"; "" when the error has none.
    reason: str = ""
    #: The detail's fields, values as text: {"index": "0"} for a refused pose,
    #: {"session_id": ...} for a missing session, {"field": ...} for an invalid field.
    metadata: Mapping[str, str] = dataclasses.field(default_factory=dict)

    @classmethod
    def from_proto(
        cls, m: orchestrator_pb2.EpisodeFailed, episode_id: str, timestamp_ns: int
    ) -> Failed:
        e = m.error
        ours = m.HasField("error") and e.domain == ERROR_DOMAIN
        return cls(
            episode_id=episode_id,
            timestamp_ns=timestamp_ns,
            stage=m.stage,
            message=m.message,
            partial=EpisodeResult.from_proto(m.partial),
            code=_STATUS_CODES.get(e.code) if m.HasField("error") else None,
            reason=e.reason if ours else "",
            metadata=dict(e.metadata) if ours else {},
        )


Event = Union[StepStarted, MapUpdated, PlannerDecided, TrajectoryExecuted, Finished, Failed]


def event_from_proto(m: orchestrator_pb2.RunEpisodeResponse) -> Event:
    """The typed event of one `RunEpisodeResponse`."""
    common = {"episode_id": m.episode_id, "timestamp_ns": m.timestamp_ns}
    kind = m.WhichOneof("event")
    if kind == "step_started":
        return StepStarted(step=m.step_started.step, **common)
    if kind == "map_updated":
        c = m.map_updated.counts
        return MapUpdated(
            step=m.map_updated.step,
            blocks=c.blocks,
            objects=c.objects,
            regions=c.regions,
            rooms=c.rooms,
            frontiers=c.frontiers,
            **common,
        )
    if kind == "planner_decided":
        d, u = m.planner_decided.decision, m.planner_decided.usage
        next_step: tuple[str, ...] | None = None
        if d.steps:
            first = d.steps[0]
            which = first.WhichOneof("step")
            if which == "goto_object":
                next_step = ("object", first.goto_object.room_id, first.goto_object.object_id)
            elif which == "goto_frontier":
                next_step = ("frontier", first.goto_frontier.frontier_id)
        return PlannerDecided(
            step=m.planner_decided.step,
            answer=d.answer,
            confidence_level=d.confidence_level,
            is_confident=d.is_confident,
            explanation_answer=d.explanation_answer,
            next_step=next_step,
            agent_room_id=m.planner_decided.agent_room_id,
            prompt_tokens=u.prompt_tokens,
            completion_tokens=u.completion_tokens,
            model=u.model,
            **common,
        )
    if kind == "trajectory_executed":
        t = m.trajectory_executed
        return TrajectoryExecuted(
            step=t.step, target_id=t.target_id, frames=t.frames, length_m=t.length_m, **common
        )
    if kind == "finished":
        return Finished(result=EpisodeResult.from_proto(m.finished.result), **common)
    if kind == "failed":
        return Failed.from_proto(m.failed, **common)
    raise ValueError(f"RunEpisodeResponse.event: unknown or unset ({kind!r})")


@dataclasses.dataclass(frozen=True)
class Result:
    """The outcome of `Client.ask`."""

    answer: str
    confident: bool
    planning_steps: int
    trajectory_length_m: float
    #: None when no answer key was given.
    success: bool | None
    episode_id: str
    events: tuple[Event, ...]
    prompt_tokens: int = 0
    completion_tokens: int = 0


class EpisodeError(RuntimeError):
    """The episode failed (a `Failed` event) or the stream ended without an outcome.

    For a failed episode `failed` is its event and `stage`, `code`, `reason` and `metadata` are
    the event's (see `Failed`); without one they are "", None, "" and {}.
    """

    def __init__(self, message: str, events: Sequence[Event], failed: Failed | None = None):
        super().__init__(message)
        self.events = tuple(events)
        self.failed = failed

    @classmethod
    def of(cls, failed: Failed, events: Sequence[Event]) -> EpisodeError:
        """The error for a `Failed` event."""
        return cls(f"the episode failed in {failed.stage}: {failed.message}", events, failed)

    @property
    def stage(self) -> str:
        return self.failed.stage if self.failed else ""

    @property
    def code(self) -> grpc.StatusCode | None:
        return self.failed.code if self.failed else None

    @property
    def reason(self) -> str:
        return self.failed.reason if self.failed else ""

    @property
    def metadata(self) -> Mapping[str, str]:
        return self.failed.metadata if self.failed else {}


class Client:
    """A connection to the orchestrator.

    `url` is `http://host:port` (plaintext) or `https://host:port` (TLS; `tls` gives the CA and,
    for mutual TLS, the client certificate). `token` is sent as a bearer token on every call.
    `timeout` bounds a whole episode, in seconds (None: no deadline); `connect_timeout` how
    long to wait for the connection before raising `ConnectionError`.
    """

    def __init__(
        self,
        url: str,
        timeout: float | None = 600.0,
        tls: Security | None = None,
        token: str | None = None,
        connect_timeout: float = 10.0,
    ) -> None:
        for name, value in (("timeout", timeout), ("connect_timeout", connect_timeout)):
            if value is not None and not (value > 0 and math.isfinite(value)):
                raise ValueError(f"{name}: {value!r} is not a positive number of seconds")
        security = tls or Security()
        if token is not None:
            security = dataclasses.replace(security, token=token)
        self.url = url
        self.timeout = timeout
        self.connect_timeout = connect_timeout
        self._metadata = security.metadata()
        self._channel = security.channel(url)
        self._stub = orchestrator_pb2_grpc.OrchestratorServiceStub(self._channel)

    def close(self) -> None:
        self._channel.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def episodes(
        self,
        question: str,
        choices: Sequence[str] | None = None,
        seed: int | None = None,
        answer_key: str | None = None,
        max_steps: int | None = None,
        *,
        scene_id: str | None = None,
        start_pose: tuple[float, float, float] | None = None,
        environment: str | None = None,
        episode_id: str | None = None,
    ) -> Iterator[Event]:
        """Runs one episode and yields its events as they happen.

        The scene is a simulator house (`seed`, default 0) or an environment-specific
        `scene_id`; `environment` is the address of an external `EnvironmentService` (empty:
        the orchestrator's configured one). `start_pose` is (x m, y m, yaw rad) in the z-up
        world. Closing the iterator early cancels the episode.
        """
        request = build_request(
            question,
            choices=choices,
            seed=seed,
            answer_key=answer_key,
            max_steps=max_steps,
            scene_id=scene_id,
            start_pose=start_pose,
            environment=environment,
            episode_id=episode_id,
        )
        try:
            grpc.channel_ready_future(self._channel).result(timeout=self.connect_timeout)
        except grpc.FutureTimeoutError:
            raise ConnectionError(
                f"connecting to the orchestrator at {self.url}: "
                f"not reachable within {self.connect_timeout:g} s"
            ) from None
        call = self._stub.RunEpisode(request, timeout=self.timeout, metadata=self._metadata)
        try:
            for message in call:
                yield event_from_proto(message)
        finally:
            call.cancel()

    def ask(
        self,
        question: str,
        choices: Sequence[str] | None = None,
        seed: int | None = None,
        answer_key: str | None = None,
        max_steps: int | None = None,
        *,
        scene_id: str | None = None,
        start_pose: tuple[float, float, float] | None = None,
        environment: str | None = None,
        episode_id: str | None = None,
    ) -> Result:
        """Runs one episode to its end (arguments as `episodes`); raises `EpisodeError` when
        it fails."""
        events: list[Event] = []
        for event in self.episodes(
            question,
            choices,
            seed,
            answer_key,
            max_steps,
            scene_id=scene_id,
            start_pose=start_pose,
            environment=environment,
            episode_id=episode_id,
        ):
            events.append(event)
            if isinstance(event, Failed):
                raise EpisodeError.of(event, events)
            if isinstance(event, Finished):
                r = event.result
                return Result(
                    answer=r.answer,
                    confident=r.confident,
                    planning_steps=r.planning_steps,
                    trajectory_length_m=r.trajectory_length_m,
                    success=r.success,
                    episode_id=event.episode_id,
                    events=tuple(events),
                    prompt_tokens=r.prompt_tokens,
                    completion_tokens=r.completion_tokens,
                )
        raise EpisodeError("the orchestrator ended the stream without a result", events)


def build_request(
    question: str,
    *,
    choices: Sequence[str] | None = None,
    seed: int | None = None,
    answer_key: str | None = None,
    max_steps: int | None = None,
    scene_id: str | None = None,
    start_pose: tuple[float, float, float] | None = None,
    environment: str | None = None,
    episode_id: str | None = None,
) -> orchestrator_pb2.RunEpisodeRequest:
    """The `RunEpisodeRequest` for `Client.episodes`' arguments, validated."""
    if not question.strip():
        raise ValueError("question: empty")
    if isinstance(choices, str):
        raise ValueError("choices: a sequence of strings, not one string")
    if seed is not None and scene_id is not None:
        raise ValueError("seed and scene_id: give one scene")
    if seed is not None and not 0 <= seed < 2**64:
        raise ValueError(f"seed: {seed} is not a u64")
    if max_steps is not None and not 0 < max_steps < 2**32:
        raise ValueError(f"max_steps: {max_steps} is not a positive u32")
    scene = (
        environment_pb2.SceneSpec(scene_id=scene_id)
        if scene_id is not None
        else environment_pb2.SceneSpec(house_seed=seed or 0)
    )
    target = orchestrator_pb2.EnvironmentTarget(scene=scene, address=environment or "")
    if start_pose is not None:
        x, y, yaw = (float(v) for v in start_pose)
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            raise ValueError(f"start_pose: {start_pose!r} is not finite")
        target.start_pose.CopyFrom(geometry_pb2.Pose2D(x=x, y=y, yaw_rad=yaw))
    overrides = orchestrator_pb2.LoopOverrides()
    if max_steps is not None:
        overrides.max_steps = max_steps
    return orchestrator_pb2.RunEpisodeRequest(
        question=question,
        choices=list(choices or []),
        environment=target,
        overrides=overrides,
        answer_key=answer_key or "",
        episode_id=episode_id or "",
    )
