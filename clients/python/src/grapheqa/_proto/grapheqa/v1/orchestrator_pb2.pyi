from grapheqa._proto.grapheqa.v1 import environment_pb2 as _environment_pb2
from grapheqa._proto.grapheqa.v1 import geometry_pb2 as _geometry_pb2
from grapheqa._proto.grapheqa.v1 import mapping_pb2 as _mapping_pb2
from grapheqa._proto.grapheqa.v1 import planner_pb2 as _planner_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class Variant(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    VARIANT_UNSPECIFIED: _ClassVar[Variant]
    VARIANT_FULL: _ClassVar[Variant]
    VARIANT_SCENE_GRAPH_ONLY: _ClassVar[Variant]
    VARIANT_VISION_ONLY: _ClassVar[Variant]
    VARIANT_NO_ENRICHMENT: _ClassVar[Variant]
    VARIANT_CURRENT_VIEW: _ClassVar[Variant]
    VARIANT_MAP_FIRST: _ClassVar[Variant]

class EpisodeState(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    EPISODE_STATE_UNSPECIFIED: _ClassVar[EpisodeState]
    EPISODE_STATE_RUNNING: _ClassVar[EpisodeState]
    EPISODE_STATE_FINISHED: _ClassVar[EpisodeState]
    EPISODE_STATE_FAILED: _ClassVar[EpisodeState]
    EPISODE_STATE_CANCELLED: _ClassVar[EpisodeState]
VARIANT_UNSPECIFIED: Variant
VARIANT_FULL: Variant
VARIANT_SCENE_GRAPH_ONLY: Variant
VARIANT_VISION_ONLY: Variant
VARIANT_NO_ENRICHMENT: Variant
VARIANT_CURRENT_VIEW: Variant
VARIANT_MAP_FIRST: Variant
EPISODE_STATE_UNSPECIFIED: EpisodeState
EPISODE_STATE_RUNNING: EpisodeState
EPISODE_STATE_FINISHED: EpisodeState
EPISODE_STATE_FAILED: EpisodeState
EPISODE_STATE_CANCELLED: EpisodeState

class EnvironmentTarget(_message.Message):
    __slots__ = ("scene", "start_pose", "address")
    SCENE_FIELD_NUMBER: _ClassVar[int]
    START_POSE_FIELD_NUMBER: _ClassVar[int]
    ADDRESS_FIELD_NUMBER: _ClassVar[int]
    scene: _environment_pb2.SceneSpec
    start_pose: _geometry_pb2.Pose2D
    address: str
    def __init__(self, scene: _Optional[_Union[_environment_pb2.SceneSpec, _Mapping]] = ..., start_pose: _Optional[_Union[_geometry_pb2.Pose2D, _Mapping]] = ..., address: _Optional[str] = ...) -> None: ...

class LoopOverrides(_message.Message):
    __slots__ = ("max_steps", "confidence_threshold", "top_k", "variant")
    MAX_STEPS_FIELD_NUMBER: _ClassVar[int]
    CONFIDENCE_THRESHOLD_FIELD_NUMBER: _ClassVar[int]
    TOP_K_FIELD_NUMBER: _ClassVar[int]
    VARIANT_FIELD_NUMBER: _ClassVar[int]
    max_steps: int
    confidence_threshold: float
    top_k: int
    variant: Variant
    def __init__(self, max_steps: _Optional[int] = ..., confidence_threshold: _Optional[float] = ..., top_k: _Optional[int] = ..., variant: _Optional[_Union[Variant, str]] = ...) -> None: ...

class RunEpisodeRequest(_message.Message):
    __slots__ = ("question", "choices", "environment", "overrides", "answer_key", "episode_id")
    QUESTION_FIELD_NUMBER: _ClassVar[int]
    CHOICES_FIELD_NUMBER: _ClassVar[int]
    ENVIRONMENT_FIELD_NUMBER: _ClassVar[int]
    OVERRIDES_FIELD_NUMBER: _ClassVar[int]
    ANSWER_KEY_FIELD_NUMBER: _ClassVar[int]
    EPISODE_ID_FIELD_NUMBER: _ClassVar[int]
    question: str
    choices: _containers.RepeatedScalarFieldContainer[str]
    environment: EnvironmentTarget
    overrides: LoopOverrides
    answer_key: str
    episode_id: str
    def __init__(self, question: _Optional[str] = ..., choices: _Optional[_Iterable[str]] = ..., environment: _Optional[_Union[EnvironmentTarget, _Mapping]] = ..., overrides: _Optional[_Union[LoopOverrides, _Mapping]] = ..., answer_key: _Optional[str] = ..., episode_id: _Optional[str] = ...) -> None: ...

class StepStarted(_message.Message):
    __slots__ = ("step",)
    STEP_FIELD_NUMBER: _ClassVar[int]
    step: int
    def __init__(self, step: _Optional[int] = ...) -> None: ...

class MapUpdated(_message.Message):
    __slots__ = ("step", "counts")
    STEP_FIELD_NUMBER: _ClassVar[int]
    COUNTS_FIELD_NUMBER: _ClassVar[int]
    step: int
    counts: _mapping_pb2.MapCounts
    def __init__(self, step: _Optional[int] = ..., counts: _Optional[_Union[_mapping_pb2.MapCounts, _Mapping]] = ...) -> None: ...

class PlannerDecided(_message.Message):
    __slots__ = ("step", "decision", "usage", "agent_room_id")
    STEP_FIELD_NUMBER: _ClassVar[int]
    DECISION_FIELD_NUMBER: _ClassVar[int]
    USAGE_FIELD_NUMBER: _ClassVar[int]
    AGENT_ROOM_ID_FIELD_NUMBER: _ClassVar[int]
    step: int
    decision: _planner_pb2.PlannerDecision
    usage: _planner_pb2.Usage
    agent_room_id: str
    def __init__(self, step: _Optional[int] = ..., decision: _Optional[_Union[_planner_pb2.PlannerDecision, _Mapping]] = ..., usage: _Optional[_Union[_planner_pb2.Usage, _Mapping]] = ..., agent_room_id: _Optional[str] = ...) -> None: ...

class TrajectoryExecuted(_message.Message):
    __slots__ = ("step", "target_id", "frames", "length_m")
    STEP_FIELD_NUMBER: _ClassVar[int]
    TARGET_ID_FIELD_NUMBER: _ClassVar[int]
    FRAMES_FIELD_NUMBER: _ClassVar[int]
    LENGTH_M_FIELD_NUMBER: _ClassVar[int]
    step: int
    target_id: str
    frames: int
    length_m: float
    def __init__(self, step: _Optional[int] = ..., target_id: _Optional[str] = ..., frames: _Optional[int] = ..., length_m: _Optional[float] = ...) -> None: ...

class StageLatency(_message.Message):
    __slots__ = ("stage", "total_ms", "calls")
    STAGE_FIELD_NUMBER: _ClassVar[int]
    TOTAL_MS_FIELD_NUMBER: _ClassVar[int]
    CALLS_FIELD_NUMBER: _ClassVar[int]
    stage: str
    total_ms: float
    calls: int
    def __init__(self, stage: _Optional[str] = ..., total_ms: _Optional[float] = ..., calls: _Optional[int] = ...) -> None: ...

class EpisodeResult(_message.Message):
    __slots__ = ("answer", "confident", "planning_steps", "trajectory_length_m", "prompt_tokens", "completion_tokens", "latencies", "success", "start_source")
    ANSWER_FIELD_NUMBER: _ClassVar[int]
    CONFIDENT_FIELD_NUMBER: _ClassVar[int]
    PLANNING_STEPS_FIELD_NUMBER: _ClassVar[int]
    TRAJECTORY_LENGTH_M_FIELD_NUMBER: _ClassVar[int]
    PROMPT_TOKENS_FIELD_NUMBER: _ClassVar[int]
    COMPLETION_TOKENS_FIELD_NUMBER: _ClassVar[int]
    LATENCIES_FIELD_NUMBER: _ClassVar[int]
    SUCCESS_FIELD_NUMBER: _ClassVar[int]
    START_SOURCE_FIELD_NUMBER: _ClassVar[int]
    answer: str
    confident: bool
    planning_steps: int
    trajectory_length_m: float
    prompt_tokens: int
    completion_tokens: int
    latencies: _containers.RepeatedCompositeFieldContainer[StageLatency]
    success: bool
    start_source: str
    def __init__(self, answer: _Optional[str] = ..., confident: _Optional[bool] = ..., planning_steps: _Optional[int] = ..., trajectory_length_m: _Optional[float] = ..., prompt_tokens: _Optional[int] = ..., completion_tokens: _Optional[int] = ..., latencies: _Optional[_Iterable[_Union[StageLatency, _Mapping]]] = ..., success: _Optional[bool] = ..., start_source: _Optional[str] = ...) -> None: ...

class EpisodeFinished(_message.Message):
    __slots__ = ("result",)
    RESULT_FIELD_NUMBER: _ClassVar[int]
    result: EpisodeResult
    def __init__(self, result: _Optional[_Union[EpisodeResult, _Mapping]] = ...) -> None: ...

class EpisodeFailed(_message.Message):
    __slots__ = ("stage", "message", "partial", "error")
    STAGE_FIELD_NUMBER: _ClassVar[int]
    MESSAGE_FIELD_NUMBER: _ClassVar[int]
    PARTIAL_FIELD_NUMBER: _ClassVar[int]
    ERROR_FIELD_NUMBER: _ClassVar[int]
    stage: str
    message: str
    partial: EpisodeResult
    error: ErrorStatus
    def __init__(self, stage: _Optional[str] = ..., message: _Optional[str] = ..., partial: _Optional[_Union[EpisodeResult, _Mapping]] = ..., error: _Optional[_Union[ErrorStatus, _Mapping]] = ...) -> None: ...

class ErrorStatus(_message.Message):
    __slots__ = ("code", "message", "reason", "domain", "metadata")
    class MetadataEntry(_message.Message):
        __slots__ = ("key", "value")
        KEY_FIELD_NUMBER: _ClassVar[int]
        VALUE_FIELD_NUMBER: _ClassVar[int]
        key: str
        value: str
        def __init__(self, key: _Optional[str] = ..., value: _Optional[str] = ...) -> None: ...
    CODE_FIELD_NUMBER: _ClassVar[int]
    MESSAGE_FIELD_NUMBER: _ClassVar[int]
    REASON_FIELD_NUMBER: _ClassVar[int]
    DOMAIN_FIELD_NUMBER: _ClassVar[int]
    METADATA_FIELD_NUMBER: _ClassVar[int]
    code: int
    message: str
    reason: str
    domain: str
    metadata: _containers.ScalarMap[str, str]
    def __init__(self, code: _Optional[int] = ..., message: _Optional[str] = ..., reason: _Optional[str] = ..., domain: _Optional[str] = ..., metadata: _Optional[_Mapping[str, str]] = ...) -> None: ...

class RunEpisodeResponse(_message.Message):
    __slots__ = ("episode_id", "timestamp_ns", "step_started", "map_updated", "planner_decided", "trajectory_executed", "finished", "failed")
    EPISODE_ID_FIELD_NUMBER: _ClassVar[int]
    TIMESTAMP_NS_FIELD_NUMBER: _ClassVar[int]
    STEP_STARTED_FIELD_NUMBER: _ClassVar[int]
    MAP_UPDATED_FIELD_NUMBER: _ClassVar[int]
    PLANNER_DECIDED_FIELD_NUMBER: _ClassVar[int]
    TRAJECTORY_EXECUTED_FIELD_NUMBER: _ClassVar[int]
    FINISHED_FIELD_NUMBER: _ClassVar[int]
    FAILED_FIELD_NUMBER: _ClassVar[int]
    episode_id: str
    timestamp_ns: int
    step_started: StepStarted
    map_updated: MapUpdated
    planner_decided: PlannerDecided
    trajectory_executed: TrajectoryExecuted
    finished: EpisodeFinished
    failed: EpisodeFailed
    def __init__(self, episode_id: _Optional[str] = ..., timestamp_ns: _Optional[int] = ..., step_started: _Optional[_Union[StepStarted, _Mapping]] = ..., map_updated: _Optional[_Union[MapUpdated, _Mapping]] = ..., planner_decided: _Optional[_Union[PlannerDecided, _Mapping]] = ..., trajectory_executed: _Optional[_Union[TrajectoryExecuted, _Mapping]] = ..., finished: _Optional[_Union[EpisodeFinished, _Mapping]] = ..., failed: _Optional[_Union[EpisodeFailed, _Mapping]] = ...) -> None: ...

class EpisodeRecord(_message.Message):
    __slots__ = ("episode_id", "state", "request", "events", "result", "started_ns")
    EPISODE_ID_FIELD_NUMBER: _ClassVar[int]
    STATE_FIELD_NUMBER: _ClassVar[int]
    REQUEST_FIELD_NUMBER: _ClassVar[int]
    EVENTS_FIELD_NUMBER: _ClassVar[int]
    RESULT_FIELD_NUMBER: _ClassVar[int]
    STARTED_NS_FIELD_NUMBER: _ClassVar[int]
    episode_id: str
    state: EpisodeState
    request: RunEpisodeRequest
    events: _containers.RepeatedCompositeFieldContainer[RunEpisodeResponse]
    result: EpisodeResult
    started_ns: int
    def __init__(self, episode_id: _Optional[str] = ..., state: _Optional[_Union[EpisodeState, str]] = ..., request: _Optional[_Union[RunEpisodeRequest, _Mapping]] = ..., events: _Optional[_Iterable[_Union[RunEpisodeResponse, _Mapping]]] = ..., result: _Optional[_Union[EpisodeResult, _Mapping]] = ..., started_ns: _Optional[int] = ...) -> None: ...

class GetEpisodeRequest(_message.Message):
    __slots__ = ("episode_id",)
    EPISODE_ID_FIELD_NUMBER: _ClassVar[int]
    episode_id: str
    def __init__(self, episode_id: _Optional[str] = ...) -> None: ...

class GetEpisodeResponse(_message.Message):
    __slots__ = ("record",)
    RECORD_FIELD_NUMBER: _ClassVar[int]
    record: EpisodeRecord
    def __init__(self, record: _Optional[_Union[EpisodeRecord, _Mapping]] = ...) -> None: ...

class ListEpisodesRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class ListEpisodesResponse(_message.Message):
    __slots__ = ("records",)
    RECORDS_FIELD_NUMBER: _ClassVar[int]
    records: _containers.RepeatedCompositeFieldContainer[EpisodeRecord]
    def __init__(self, records: _Optional[_Iterable[_Union[EpisodeRecord, _Mapping]]] = ...) -> None: ...
