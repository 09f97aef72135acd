from grapheqa._proto.grapheqa.v1 import geometry_pb2 as _geometry_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class ObjectNode(_message.Message):
    __slots__ = ("id", "label", "centroid", "bounding_box", "color_r", "color_g", "color_b", "color_name", "observation_count", "closest_view_m", "region_id", "room_id")
    ID_FIELD_NUMBER: _ClassVar[int]
    LABEL_FIELD_NUMBER: _ClassVar[int]
    CENTROID_FIELD_NUMBER: _ClassVar[int]
    BOUNDING_BOX_FIELD_NUMBER: _ClassVar[int]
    COLOR_R_FIELD_NUMBER: _ClassVar[int]
    COLOR_G_FIELD_NUMBER: _ClassVar[int]
    COLOR_B_FIELD_NUMBER: _ClassVar[int]
    COLOR_NAME_FIELD_NUMBER: _ClassVar[int]
    OBSERVATION_COUNT_FIELD_NUMBER: _ClassVar[int]
    CLOSEST_VIEW_M_FIELD_NUMBER: _ClassVar[int]
    REGION_ID_FIELD_NUMBER: _ClassVar[int]
    ROOM_ID_FIELD_NUMBER: _ClassVar[int]
    id: str
    label: str
    centroid: _geometry_pb2.Vec3
    bounding_box: _geometry_pb2.Box3
    color_r: int
    color_g: int
    color_b: int
    color_name: str
    observation_count: int
    closest_view_m: float
    region_id: str
    room_id: str
    def __init__(self, id: _Optional[str] = ..., label: _Optional[str] = ..., centroid: _Optional[_Union[_geometry_pb2.Vec3, _Mapping]] = ..., bounding_box: _Optional[_Union[_geometry_pb2.Box3, _Mapping]] = ..., color_r: _Optional[int] = ..., color_g: _Optional[int] = ..., color_b: _Optional[int] = ..., color_name: _Optional[str] = ..., observation_count: _Optional[int] = ..., closest_view_m: _Optional[float] = ..., region_id: _Optional[str] = ..., room_id: _Optional[str] = ...) -> None: ...

class RegionNode(_message.Message):
    __slots__ = ("id", "position", "clearance_m", "room_id", "neighbour_ids")
    ID_FIELD_NUMBER: _ClassVar[int]
    POSITION_FIELD_NUMBER: _ClassVar[int]
    CLEARANCE_M_FIELD_NUMBER: _ClassVar[int]
    ROOM_ID_FIELD_NUMBER: _ClassVar[int]
    NEIGHBOUR_IDS_FIELD_NUMBER: _ClassVar[int]
    id: str
    position: _geometry_pb2.Vec3
    clearance_m: float
    room_id: str
    neighbour_ids: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, id: _Optional[str] = ..., position: _Optional[_Union[_geometry_pb2.Vec3, _Mapping]] = ..., clearance_m: _Optional[float] = ..., room_id: _Optional[str] = ..., neighbour_ids: _Optional[_Iterable[str]] = ...) -> None: ...

class FrontierNode(_message.Message):
    __slots__ = ("id", "position", "unexplored_area_m2", "room_id", "object_ids")
    ID_FIELD_NUMBER: _ClassVar[int]
    POSITION_FIELD_NUMBER: _ClassVar[int]
    UNEXPLORED_AREA_M2_FIELD_NUMBER: _ClassVar[int]
    ROOM_ID_FIELD_NUMBER: _ClassVar[int]
    OBJECT_IDS_FIELD_NUMBER: _ClassVar[int]
    id: str
    position: _geometry_pb2.Vec3
    unexplored_area_m2: float
    room_id: str
    object_ids: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, id: _Optional[str] = ..., position: _Optional[_Union[_geometry_pb2.Vec3, _Mapping]] = ..., unexplored_area_m2: _Optional[float] = ..., room_id: _Optional[str] = ..., object_ids: _Optional[_Iterable[str]] = ...) -> None: ...

class RoomNode(_message.Message):
    __slots__ = ("id", "label", "centroid", "polygon", "neighbour_ids")
    ID_FIELD_NUMBER: _ClassVar[int]
    LABEL_FIELD_NUMBER: _ClassVar[int]
    CENTROID_FIELD_NUMBER: _ClassVar[int]
    POLYGON_FIELD_NUMBER: _ClassVar[int]
    NEIGHBOUR_IDS_FIELD_NUMBER: _ClassVar[int]
    id: str
    label: str
    centroid: _geometry_pb2.Vec3
    polygon: _containers.RepeatedCompositeFieldContainer[_geometry_pb2.Vec2]
    neighbour_ids: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, id: _Optional[str] = ..., label: _Optional[str] = ..., centroid: _Optional[_Union[_geometry_pb2.Vec3, _Mapping]] = ..., polygon: _Optional[_Iterable[_Union[_geometry_pb2.Vec2, _Mapping]]] = ..., neighbour_ids: _Optional[_Iterable[str]] = ...) -> None: ...

class BuildingNode(_message.Message):
    __slots__ = ("id", "position")
    ID_FIELD_NUMBER: _ClassVar[int]
    POSITION_FIELD_NUMBER: _ClassVar[int]
    id: str
    position: _geometry_pb2.Vec3
    def __init__(self, id: _Optional[str] = ..., position: _Optional[_Union[_geometry_pb2.Vec3, _Mapping]] = ...) -> None: ...

class AgentNode(_message.Message):
    __slots__ = ("position", "yaw_rad", "region_id", "room_id")
    POSITION_FIELD_NUMBER: _ClassVar[int]
    YAW_RAD_FIELD_NUMBER: _ClassVar[int]
    REGION_ID_FIELD_NUMBER: _ClassVar[int]
    ROOM_ID_FIELD_NUMBER: _ClassVar[int]
    position: _geometry_pb2.Vec3
    yaw_rad: float
    region_id: str
    room_id: str
    def __init__(self, position: _Optional[_Union[_geometry_pb2.Vec3, _Mapping]] = ..., yaw_rad: _Optional[float] = ..., region_id: _Optional[str] = ..., room_id: _Optional[str] = ...) -> None: ...

class SceneGraph(_message.Message):
    __slots__ = ("version", "objects", "regions", "frontiers", "rooms", "building", "agent")
    VERSION_FIELD_NUMBER: _ClassVar[int]
    OBJECTS_FIELD_NUMBER: _ClassVar[int]
    REGIONS_FIELD_NUMBER: _ClassVar[int]
    FRONTIERS_FIELD_NUMBER: _ClassVar[int]
    ROOMS_FIELD_NUMBER: _ClassVar[int]
    BUILDING_FIELD_NUMBER: _ClassVar[int]
    AGENT_FIELD_NUMBER: _ClassVar[int]
    version: int
    objects: _containers.RepeatedCompositeFieldContainer[ObjectNode]
    regions: _containers.RepeatedCompositeFieldContainer[RegionNode]
    frontiers: _containers.RepeatedCompositeFieldContainer[FrontierNode]
    rooms: _containers.RepeatedCompositeFieldContainer[RoomNode]
    building: BuildingNode
    agent: AgentNode
    def __init__(self, version: _Optional[int] = ..., objects: _Optional[_Iterable[_Union[ObjectNode, _Mapping]]] = ..., regions: _Optional[_Iterable[_Union[RegionNode, _Mapping]]] = ..., frontiers: _Optional[_Iterable[_Union[FrontierNode, _Mapping]]] = ..., rooms: _Optional[_Iterable[_Union[RoomNode, _Mapping]]] = ..., building: _Optional[_Union[BuildingNode, _Mapping]] = ..., agent: _Optional[_Union[AgentNode, _Mapping]] = ...) -> None: ...

class RoomLabel(_message.Message):
    __slots__ = ("room_id", "label")
    ROOM_ID_FIELD_NUMBER: _ClassVar[int]
    LABEL_FIELD_NUMBER: _ClassVar[int]
    room_id: str
    label: str
    def __init__(self, room_id: _Optional[str] = ..., label: _Optional[str] = ...) -> None: ...
