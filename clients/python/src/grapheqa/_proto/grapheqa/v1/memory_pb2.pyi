from grapheqa._proto.grapheqa.v1 import geometry_pb2 as _geometry_pb2
from grapheqa._proto.grapheqa.v1 import sensor_pb2 as _sensor_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class ImageLayout(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    IMAGE_LAYOUT_UNSPECIFIED: _ClassVar[ImageLayout]
    IMAGE_LAYOUT_SEPARATE: _ClassVar[ImageLayout]
    IMAGE_LAYOUT_COMPOSITE: _ClassVar[ImageLayout]
IMAGE_LAYOUT_UNSPECIFIED: ImageLayout
IMAGE_LAYOUT_SEPARATE: ImageLayout
IMAGE_LAYOUT_COMPOSITE: ImageLayout

class AddFramesRequest(_message.Message):
    __slots__ = ("session_id", "frame", "starts_trajectory")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    STARTS_TRAJECTORY_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    frame: _sensor_pb2.SensorFrame
    starts_trajectory: bool
    def __init__(self, session_id: _Optional[str] = ..., frame: _Optional[_Union[_sensor_pb2.SensorFrame, _Mapping]] = ..., starts_trajectory: _Optional[bool] = ...) -> None: ...

class AddFramesResponse(_message.Message):
    __slots__ = ("received", "kept", "dropped_by_sampling", "dropped_black", "dropped_duplicate")
    RECEIVED_FIELD_NUMBER: _ClassVar[int]
    KEPT_FIELD_NUMBER: _ClassVar[int]
    DROPPED_BY_SAMPLING_FIELD_NUMBER: _ClassVar[int]
    DROPPED_BLACK_FIELD_NUMBER: _ClassVar[int]
    DROPPED_DUPLICATE_FIELD_NUMBER: _ClassVar[int]
    received: int
    kept: int
    dropped_by_sampling: int
    dropped_black: int
    dropped_duplicate: int
    def __init__(self, received: _Optional[int] = ..., kept: _Optional[int] = ..., dropped_by_sampling: _Optional[int] = ..., dropped_black: _Optional[int] = ..., dropped_duplicate: _Optional[int] = ...) -> None: ...

class Task(_message.Message):
    __slots__ = ("question", "choices", "keywords")
    QUESTION_FIELD_NUMBER: _ClassVar[int]
    CHOICES_FIELD_NUMBER: _ClassVar[int]
    KEYWORDS_FIELD_NUMBER: _ClassVar[int]
    question: str
    choices: _containers.RepeatedScalarFieldContainer[str]
    keywords: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, question: _Optional[str] = ..., choices: _Optional[_Iterable[str]] = ..., keywords: _Optional[_Iterable[str]] = ...) -> None: ...

class TopKRequest(_message.Message):
    __slots__ = ("session_id", "task", "k", "layout")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    TASK_FIELD_NUMBER: _ClassVar[int]
    K_FIELD_NUMBER: _ClassVar[int]
    LAYOUT_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    task: Task
    k: int
    layout: ImageLayout
    def __init__(self, session_id: _Optional[str] = ..., task: _Optional[_Union[Task, _Mapping]] = ..., k: _Optional[int] = ..., layout: _Optional[_Union[ImageLayout, str]] = ...) -> None: ...

class ScoredFrame(_message.Message):
    __slots__ = ("frame_index", "score", "world_from_camera", "image")
    FRAME_INDEX_FIELD_NUMBER: _ClassVar[int]
    SCORE_FIELD_NUMBER: _ClassVar[int]
    WORLD_FROM_CAMERA_FIELD_NUMBER: _ClassVar[int]
    IMAGE_FIELD_NUMBER: _ClassVar[int]
    frame_index: int
    score: float
    world_from_camera: _geometry_pb2.Pose
    image: _sensor_pb2.EncodedImage
    def __init__(self, frame_index: _Optional[int] = ..., score: _Optional[float] = ..., world_from_camera: _Optional[_Union[_geometry_pb2.Pose, _Mapping]] = ..., image: _Optional[_Union[_sensor_pb2.EncodedImage, _Mapping]] = ...) -> None: ...

class TopKResponse(_message.Message):
    __slots__ = ("frames", "current_view", "composite", "query")
    FRAMES_FIELD_NUMBER: _ClassVar[int]
    CURRENT_VIEW_FIELD_NUMBER: _ClassVar[int]
    COMPOSITE_FIELD_NUMBER: _ClassVar[int]
    QUERY_FIELD_NUMBER: _ClassVar[int]
    frames: _containers.RepeatedCompositeFieldContainer[ScoredFrame]
    current_view: ScoredFrame
    composite: _sensor_pb2.EncodedImage
    query: str
    def __init__(self, frames: _Optional[_Iterable[_Union[ScoredFrame, _Mapping]]] = ..., current_view: _Optional[_Union[ScoredFrame, _Mapping]] = ..., composite: _Optional[_Union[_sensor_pb2.EncodedImage, _Mapping]] = ..., query: _Optional[str] = ...) -> None: ...

class ListMemorySessionsRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class ListMemorySessionsResponse(_message.Message):
    __slots__ = ("session_ids",)
    SESSION_IDS_FIELD_NUMBER: _ClassVar[int]
    session_ids: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, session_ids: _Optional[_Iterable[str]] = ...) -> None: ...

class DeleteMemorySessionRequest(_message.Message):
    __slots__ = ("session_id",)
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    def __init__(self, session_id: _Optional[str] = ...) -> None: ...

class DeleteMemorySessionResponse(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...
