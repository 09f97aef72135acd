from grapheqa._proto.grapheqa.v1 import geometry_pb2 as _geometry_pb2
from grapheqa._proto.grapheqa.v1 import sensor_pb2 as _sensor_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class SceneSpec(_message.Message):
    __slots__ = ("house_seed", "house_json", "scene_id", "floor")
    HOUSE_SEED_FIELD_NUMBER: _ClassVar[int]
    HOUSE_JSON_FIELD_NUMBER: _ClassVar[int]
    SCENE_ID_FIELD_NUMBER: _ClassVar[int]
    FLOOR_FIELD_NUMBER: _ClassVar[int]
    house_seed: int
    house_json: str
    scene_id: str
    floor: int
    def __init__(self, house_seed: _Optional[int] = ..., house_json: _Optional[str] = ..., scene_id: _Optional[str] = ..., floor: _Optional[int] = ...) -> None: ...

class ResetRequest(_message.Message):
    __slots__ = ("scene", "start_pose", "look_around_frames", "session_id")
    SCENE_FIELD_NUMBER: _ClassVar[int]
    START_POSE_FIELD_NUMBER: _ClassVar[int]
    LOOK_AROUND_FRAMES_FIELD_NUMBER: _ClassVar[int]
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    scene: SceneSpec
    start_pose: _geometry_pb2.Pose2D
    look_around_frames: int
    session_id: str
    def __init__(self, scene: _Optional[_Union[SceneSpec, _Mapping]] = ..., start_pose: _Optional[_Union[_geometry_pb2.Pose2D, _Mapping]] = ..., look_around_frames: _Optional[int] = ..., session_id: _Optional[str] = ...) -> None: ...

class ResetResponse(_message.Message):
    __slots__ = ("session_id", "frame", "floor_z_m", "start_source")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    FLOOR_Z_M_FIELD_NUMBER: _ClassVar[int]
    START_SOURCE_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    frame: _sensor_pb2.SensorFrame
    floor_z_m: float
    start_source: str
    def __init__(self, session_id: _Optional[str] = ..., frame: _Optional[_Union[_sensor_pb2.SensorFrame, _Mapping]] = ..., floor_z_m: _Optional[float] = ..., start_source: _Optional[str] = ...) -> None: ...

class ExecuteRequest(_message.Message):
    __slots__ = ("session_id", "poses")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    POSES_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    poses: _containers.RepeatedCompositeFieldContainer[_geometry_pb2.Pose2D]
    def __init__(self, session_id: _Optional[str] = ..., poses: _Optional[_Iterable[_Union[_geometry_pb2.Pose2D, _Mapping]]] = ...) -> None: ...

class ExecuteResponse(_message.Message):
    __slots__ = ("frame", "distance_m")
    FRAME_FIELD_NUMBER: _ClassVar[int]
    DISTANCE_M_FIELD_NUMBER: _ClassVar[int]
    frame: _sensor_pb2.SensorFrame
    distance_m: float
    def __init__(self, frame: _Optional[_Union[_sensor_pb2.SensorFrame, _Mapping]] = ..., distance_m: _Optional[float] = ...) -> None: ...

class CloseEnvironmentSessionRequest(_message.Message):
    __slots__ = ("session_id",)
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    def __init__(self, session_id: _Optional[str] = ...) -> None: ...

class CloseEnvironmentSessionResponse(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...
