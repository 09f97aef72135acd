from grapheqa._proto.grapheqa.v1 import geometry_pb2 as _geometry_pb2
from grapheqa._proto.grapheqa.v1 import scene_graph_pb2 as _scene_graph_pb2
from grapheqa._proto.grapheqa.v1 import sensor_pb2 as _sensor_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class CellState(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    CELL_STATE_UNSPECIFIED: _ClassVar[CellState]
    CELL_STATE_UNEXPLORED: _ClassVar[CellState]
    CELL_STATE_FREE: _ClassVar[CellState]
    CELL_STATE_OCCUPIED: _ClassVar[CellState]

class FloorSource(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    FLOOR_SOURCE_UNSPECIFIED: _ClassVar[FloorSource]
    FLOOR_SOURCE_REQUEST: _ClassVar[FloorSource]
    FLOOR_SOURCE_ESTIMATED: _ClassVar[FloorSource]
    FLOOR_SOURCE_DEFAULT: _ClassVar[FloorSource]

class PathStatus(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    PATH_STATUS_UNSPECIFIED: _ClassVar[PathStatus]
    PATH_STATUS_FOUND: _ClassVar[PathStatus]
    PATH_STATUS_UNREACHABLE: _ClassVar[PathStatus]
    PATH_STATUS_IN_VIEW: _ClassVar[PathStatus]
CELL_STATE_UNSPECIFIED: CellState
CELL_STATE_UNEXPLORED: CellState
CELL_STATE_FREE: CellState
CELL_STATE_OCCUPIED: CellState
FLOOR_SOURCE_UNSPECIFIED: FloorSource
FLOOR_SOURCE_REQUEST: FloorSource
FLOOR_SOURCE_ESTIMATED: FloorSource
FLOOR_SOURCE_DEFAULT: FloorSource
PATH_STATUS_UNSPECIFIED: PathStatus
PATH_STATUS_FOUND: PathStatus
PATH_STATUS_UNREACHABLE: PathStatus
PATH_STATUS_IN_VIEW: PathStatus

class IntegrateRequest(_message.Message):
    __slots__ = ("session_id", "frame", "floor_z_m")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    FLOOR_Z_M_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    frame: _sensor_pb2.SensorFrame
    floor_z_m: float
    def __init__(self, session_id: _Optional[str] = ..., frame: _Optional[_Union[_sensor_pb2.SensorFrame, _Mapping]] = ..., floor_z_m: _Optional[float] = ...) -> None: ...

class MapCounts(_message.Message):
    __slots__ = ("blocks", "objects", "regions", "rooms", "frontiers")
    BLOCKS_FIELD_NUMBER: _ClassVar[int]
    OBJECTS_FIELD_NUMBER: _ClassVar[int]
    REGIONS_FIELD_NUMBER: _ClassVar[int]
    ROOMS_FIELD_NUMBER: _ClassVar[int]
    FRONTIERS_FIELD_NUMBER: _ClassVar[int]
    blocks: int
    objects: int
    regions: int
    rooms: int
    frontiers: int
    def __init__(self, blocks: _Optional[int] = ..., objects: _Optional[int] = ..., regions: _Optional[int] = ..., rooms: _Optional[int] = ..., frontiers: _Optional[int] = ...) -> None: ...

class IntegrateResponse(_message.Message):
    __slots__ = ("frame_index", "integrate_ms", "update_ms", "counts")
    FRAME_INDEX_FIELD_NUMBER: _ClassVar[int]
    INTEGRATE_MS_FIELD_NUMBER: _ClassVar[int]
    UPDATE_MS_FIELD_NUMBER: _ClassVar[int]
    COUNTS_FIELD_NUMBER: _ClassVar[int]
    frame_index: int
    integrate_ms: float
    update_ms: float
    counts: MapCounts
    def __init__(self, frame_index: _Optional[int] = ..., integrate_ms: _Optional[float] = ..., update_ms: _Optional[float] = ..., counts: _Optional[_Union[MapCounts, _Mapping]] = ...) -> None: ...

class OccupancyGrid(_message.Message):
    __slots__ = ("cell_size_m", "origin", "width", "height", "cells", "navigable")
    CELL_SIZE_M_FIELD_NUMBER: _ClassVar[int]
    ORIGIN_FIELD_NUMBER: _ClassVar[int]
    WIDTH_FIELD_NUMBER: _ClassVar[int]
    HEIGHT_FIELD_NUMBER: _ClassVar[int]
    CELLS_FIELD_NUMBER: _ClassVar[int]
    NAVIGABLE_FIELD_NUMBER: _ClassVar[int]
    cell_size_m: float
    origin: _geometry_pb2.Vec2
    width: int
    height: int
    cells: bytes
    navigable: bytes
    def __init__(self, cell_size_m: _Optional[float] = ..., origin: _Optional[_Union[_geometry_pb2.Vec2, _Mapping]] = ..., width: _Optional[int] = ..., height: _Optional[int] = ..., cells: _Optional[bytes] = ..., navigable: _Optional[bytes] = ...) -> None: ...

class MapFloor(_message.Message):
    __slots__ = ("z_m", "source")
    Z_M_FIELD_NUMBER: _ClassVar[int]
    SOURCE_FIELD_NUMBER: _ClassVar[int]
    z_m: float
    source: FloorSource
    def __init__(self, z_m: _Optional[float] = ..., source: _Optional[_Union[FloorSource, str]] = ...) -> None: ...

class GetOccupancyRequest(_message.Message):
    __slots__ = ("session_id",)
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    def __init__(self, session_id: _Optional[str] = ...) -> None: ...

class GetOccupancyResponse(_message.Message):
    __slots__ = ("grid", "frontiers", "agent_pose", "floor")
    GRID_FIELD_NUMBER: _ClassVar[int]
    FRONTIERS_FIELD_NUMBER: _ClassVar[int]
    AGENT_POSE_FIELD_NUMBER: _ClassVar[int]
    FLOOR_FIELD_NUMBER: _ClassVar[int]
    grid: OccupancyGrid
    frontiers: _containers.RepeatedCompositeFieldContainer[_scene_graph_pb2.FrontierNode]
    agent_pose: _geometry_pb2.Pose2D
    floor: MapFloor
    def __init__(self, grid: _Optional[_Union[OccupancyGrid, _Mapping]] = ..., frontiers: _Optional[_Iterable[_Union[_scene_graph_pb2.FrontierNode, _Mapping]]] = ..., agent_pose: _Optional[_Union[_geometry_pb2.Pose2D, _Mapping]] = ..., floor: _Optional[_Union[MapFloor, _Mapping]] = ...) -> None: ...

class GetSceneGraphRequest(_message.Message):
    __slots__ = ("session_id", "include_prompt_form", "include_spark_dsg", "omit_frontier_object_edges")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    INCLUDE_PROMPT_FORM_FIELD_NUMBER: _ClassVar[int]
    INCLUDE_SPARK_DSG_FIELD_NUMBER: _ClassVar[int]
    OMIT_FRONTIER_OBJECT_EDGES_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    include_prompt_form: bool
    include_spark_dsg: bool
    omit_frontier_object_edges: bool
    def __init__(self, session_id: _Optional[str] = ..., include_prompt_form: _Optional[bool] = ..., include_spark_dsg: _Optional[bool] = ..., omit_frontier_object_edges: _Optional[bool] = ...) -> None: ...

class GetSceneGraphResponse(_message.Message):
    __slots__ = ("graph", "prompt_form_json", "spark_dsg_json")
    GRAPH_FIELD_NUMBER: _ClassVar[int]
    PROMPT_FORM_JSON_FIELD_NUMBER: _ClassVar[int]
    SPARK_DSG_JSON_FIELD_NUMBER: _ClassVar[int]
    graph: _scene_graph_pb2.SceneGraph
    prompt_form_json: str
    spark_dsg_json: str
    def __init__(self, graph: _Optional[_Union[_scene_graph_pb2.SceneGraph, _Mapping]] = ..., prompt_form_json: _Optional[str] = ..., spark_dsg_json: _Optional[str] = ...) -> None: ...

class PlanPathRequest(_message.Message):
    __slots__ = ("session_id", "node_id", "point")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    NODE_ID_FIELD_NUMBER: _ClassVar[int]
    POINT_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    node_id: str
    point: _geometry_pb2.Vec3
    def __init__(self, session_id: _Optional[str] = ..., node_id: _Optional[str] = ..., point: _Optional[_Union[_geometry_pb2.Vec3, _Mapping]] = ...) -> None: ...

class PlanPathResponse(_message.Message):
    __slots__ = ("status", "poses", "length_m")
    STATUS_FIELD_NUMBER: _ClassVar[int]
    POSES_FIELD_NUMBER: _ClassVar[int]
    LENGTH_M_FIELD_NUMBER: _ClassVar[int]
    status: PathStatus
    poses: _containers.RepeatedCompositeFieldContainer[_geometry_pb2.Pose2D]
    length_m: float
    def __init__(self, status: _Optional[_Union[PathStatus, str]] = ..., poses: _Optional[_Iterable[_Union[_geometry_pb2.Pose2D, _Mapping]]] = ..., length_m: _Optional[float] = ...) -> None: ...

class SetRoomLabelsRequest(_message.Message):
    __slots__ = ("session_id", "labels")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    LABELS_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    labels: _containers.RepeatedCompositeFieldContainer[_scene_graph_pb2.RoomLabel]
    def __init__(self, session_id: _Optional[str] = ..., labels: _Optional[_Iterable[_Union[_scene_graph_pb2.RoomLabel, _Mapping]]] = ...) -> None: ...

class SetRoomLabelsResponse(_message.Message):
    __slots__ = ("graph_version",)
    GRAPH_VERSION_FIELD_NUMBER: _ClassVar[int]
    graph_version: int
    def __init__(self, graph_version: _Optional[int] = ...) -> None: ...

class RenderTopDownRequest(_message.Message):
    __slots__ = ("session_id", "pixels_per_m")
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    PIXELS_PER_M_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    pixels_per_m: float
    def __init__(self, session_id: _Optional[str] = ..., pixels_per_m: _Optional[float] = ...) -> None: ...

class RenderTopDownResponse(_message.Message):
    __slots__ = ("image",)
    IMAGE_FIELD_NUMBER: _ClassVar[int]
    image: _sensor_pb2.EncodedImage
    def __init__(self, image: _Optional[_Union[_sensor_pb2.EncodedImage, _Mapping]] = ...) -> None: ...

class ListMapSessionsRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class ListMapSessionsResponse(_message.Message):
    __slots__ = ("session_ids",)
    SESSION_IDS_FIELD_NUMBER: _ClassVar[int]
    session_ids: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, session_ids: _Optional[_Iterable[str]] = ...) -> None: ...

class DeleteMapSessionRequest(_message.Message):
    __slots__ = ("session_id",)
    SESSION_ID_FIELD_NUMBER: _ClassVar[int]
    session_id: str
    def __init__(self, session_id: _Optional[str] = ...) -> None: ...

class DeleteMapSessionResponse(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...
