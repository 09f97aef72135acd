from grapheqa._proto.grapheqa.v1 import scene_graph_pb2 as _scene_graph_pb2
from grapheqa._proto.grapheqa.v1 import sensor_pb2 as _sensor_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class JudgeRubric(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    JUDGE_RUBRIC_UNSPECIFIED: _ClassVar[JudgeRubric]
    JUDGE_RUBRIC_OUR_PROMPT: _ClassVar[JudgeRubric]
    JUDGE_RUBRIC_OPEN_EQA_PROMPT: _ClassVar[JudgeRubric]
    JUDGE_RUBRIC_STRING_MATCH: _ClassVar[JudgeRubric]
JUDGE_RUBRIC_UNSPECIFIED: JudgeRubric
JUDGE_RUBRIC_OUR_PROMPT: JudgeRubric
JUDGE_RUBRIC_OPEN_EQA_PROMPT: JudgeRubric
JUDGE_RUBRIC_STRING_MATCH: JudgeRubric

class GotoObjectStep(_message.Message):
    __slots__ = ("room_id", "object_id", "explanation_room", "explanation_object")
    ROOM_ID_FIELD_NUMBER: _ClassVar[int]
    OBJECT_ID_FIELD_NUMBER: _ClassVar[int]
    EXPLANATION_ROOM_FIELD_NUMBER: _ClassVar[int]
    EXPLANATION_OBJECT_FIELD_NUMBER: _ClassVar[int]
    room_id: str
    object_id: str
    explanation_room: str
    explanation_object: str
    def __init__(self, room_id: _Optional[str] = ..., object_id: _Optional[str] = ..., explanation_room: _Optional[str] = ..., explanation_object: _Optional[str] = ...) -> None: ...

class GotoFrontierStep(_message.Message):
    __slots__ = ("frontier_id", "explanation_frontier")
    FRONTIER_ID_FIELD_NUMBER: _ClassVar[int]
    EXPLANATION_FRONTIER_FIELD_NUMBER: _ClassVar[int]
    frontier_id: str
    explanation_frontier: str
    def __init__(self, frontier_id: _Optional[str] = ..., explanation_frontier: _Optional[str] = ...) -> None: ...

class PlannerStep(_message.Message):
    __slots__ = ("goto_object", "goto_frontier")
    GOTO_OBJECT_FIELD_NUMBER: _ClassVar[int]
    GOTO_FRONTIER_FIELD_NUMBER: _ClassVar[int]
    goto_object: GotoObjectStep
    goto_frontier: GotoFrontierStep
    def __init__(self, goto_object: _Optional[_Union[GotoObjectStep, _Mapping]] = ..., goto_frontier: _Optional[_Union[GotoFrontierStep, _Mapping]] = ...) -> None: ...

class PlannerDecision(_message.Message):
    __slots__ = ("answer", "explanation_answer", "confidence_level", "is_confident", "explanation_confidence", "steps", "image_description", "scene_graph_description")
    ANSWER_FIELD_NUMBER: _ClassVar[int]
    EXPLANATION_ANSWER_FIELD_NUMBER: _ClassVar[int]
    CONFIDENCE_LEVEL_FIELD_NUMBER: _ClassVar[int]
    IS_CONFIDENT_FIELD_NUMBER: _ClassVar[int]
    EXPLANATION_CONFIDENCE_FIELD_NUMBER: _ClassVar[int]
    STEPS_FIELD_NUMBER: _ClassVar[int]
    IMAGE_DESCRIPTION_FIELD_NUMBER: _ClassVar[int]
    SCENE_GRAPH_DESCRIPTION_FIELD_NUMBER: _ClassVar[int]
    answer: str
    explanation_answer: str
    confidence_level: float
    is_confident: bool
    explanation_confidence: str
    steps: _containers.RepeatedCompositeFieldContainer[PlannerStep]
    image_description: str
    scene_graph_description: str
    def __init__(self, answer: _Optional[str] = ..., explanation_answer: _Optional[str] = ..., confidence_level: _Optional[float] = ..., is_confident: _Optional[bool] = ..., explanation_confidence: _Optional[str] = ..., steps: _Optional[_Iterable[_Union[PlannerStep, _Mapping]]] = ..., image_description: _Optional[str] = ..., scene_graph_description: _Optional[str] = ...) -> None: ...

class HistoryEntry(_message.Message):
    __slots__ = ("step", "agent_state", "answer", "is_confident", "confidence_level", "action")
    STEP_FIELD_NUMBER: _ClassVar[int]
    AGENT_STATE_FIELD_NUMBER: _ClassVar[int]
    ANSWER_FIELD_NUMBER: _ClassVar[int]
    IS_CONFIDENT_FIELD_NUMBER: _ClassVar[int]
    CONFIDENCE_LEVEL_FIELD_NUMBER: _ClassVar[int]
    ACTION_FIELD_NUMBER: _ClassVar[int]
    step: int
    agent_state: str
    answer: str
    is_confident: bool
    confidence_level: float
    action: PlannerStep
    def __init__(self, step: _Optional[int] = ..., agent_state: _Optional[str] = ..., answer: _Optional[str] = ..., is_confident: _Optional[bool] = ..., confidence_level: _Optional[float] = ..., action: _Optional[_Union[PlannerStep, _Mapping]] = ...) -> None: ...

class Usage(_message.Message):
    __slots__ = ("prompt_tokens", "completion_tokens", "latency_ms", "attempts", "model")
    PROMPT_TOKENS_FIELD_NUMBER: _ClassVar[int]
    COMPLETION_TOKENS_FIELD_NUMBER: _ClassVar[int]
    LATENCY_MS_FIELD_NUMBER: _ClassVar[int]
    ATTEMPTS_FIELD_NUMBER: _ClassVar[int]
    MODEL_FIELD_NUMBER: _ClassVar[int]
    prompt_tokens: int
    completion_tokens: int
    latency_ms: float
    attempts: int
    model: str
    def __init__(self, prompt_tokens: _Optional[int] = ..., completion_tokens: _Optional[int] = ..., latency_ms: _Optional[float] = ..., attempts: _Optional[int] = ..., model: _Optional[str] = ...) -> None: ...

class PlanRequest(_message.Message):
    __slots__ = ("question", "choices", "scene_graph", "scene_graph_prompt", "images", "history", "step")
    QUESTION_FIELD_NUMBER: _ClassVar[int]
    CHOICES_FIELD_NUMBER: _ClassVar[int]
    SCENE_GRAPH_FIELD_NUMBER: _ClassVar[int]
    SCENE_GRAPH_PROMPT_FIELD_NUMBER: _ClassVar[int]
    IMAGES_FIELD_NUMBER: _ClassVar[int]
    HISTORY_FIELD_NUMBER: _ClassVar[int]
    STEP_FIELD_NUMBER: _ClassVar[int]
    question: str
    choices: _containers.RepeatedScalarFieldContainer[str]
    scene_graph: _scene_graph_pb2.SceneGraph
    scene_graph_prompt: str
    images: _containers.RepeatedCompositeFieldContainer[_sensor_pb2.EncodedImage]
    history: _containers.RepeatedCompositeFieldContainer[HistoryEntry]
    step: int
    def __init__(self, question: _Optional[str] = ..., choices: _Optional[_Iterable[str]] = ..., scene_graph: _Optional[_Union[_scene_graph_pb2.SceneGraph, _Mapping]] = ..., scene_graph_prompt: _Optional[str] = ..., images: _Optional[_Iterable[_Union[_sensor_pb2.EncodedImage, _Mapping]]] = ..., history: _Optional[_Iterable[_Union[HistoryEntry, _Mapping]]] = ..., step: _Optional[int] = ...) -> None: ...

class PlanResponse(_message.Message):
    __slots__ = ("decision", "usage", "raw_response", "prompt")
    DECISION_FIELD_NUMBER: _ClassVar[int]
    USAGE_FIELD_NUMBER: _ClassVar[int]
    RAW_RESPONSE_FIELD_NUMBER: _ClassVar[int]
    PROMPT_FIELD_NUMBER: _ClassVar[int]
    decision: PlannerDecision
    usage: Usage
    raw_response: str
    prompt: str
    def __init__(self, decision: _Optional[_Union[PlannerDecision, _Mapping]] = ..., usage: _Optional[_Union[Usage, _Mapping]] = ..., raw_response: _Optional[str] = ..., prompt: _Optional[str] = ...) -> None: ...

class RoomObjects(_message.Message):
    __slots__ = ("room_id", "object_labels")
    ROOM_ID_FIELD_NUMBER: _ClassVar[int]
    OBJECT_LABELS_FIELD_NUMBER: _ClassVar[int]
    room_id: str
    object_labels: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, room_id: _Optional[str] = ..., object_labels: _Optional[_Iterable[str]] = ...) -> None: ...

class LabelRoomsRequest(_message.Message):
    __slots__ = ("rooms", "vocabulary")
    ROOMS_FIELD_NUMBER: _ClassVar[int]
    VOCABULARY_FIELD_NUMBER: _ClassVar[int]
    rooms: _containers.RepeatedCompositeFieldContainer[RoomObjects]
    vocabulary: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, rooms: _Optional[_Iterable[_Union[RoomObjects, _Mapping]]] = ..., vocabulary: _Optional[_Iterable[str]] = ...) -> None: ...

class LabelRoomsResponse(_message.Message):
    __slots__ = ("labels", "usage")
    LABELS_FIELD_NUMBER: _ClassVar[int]
    USAGE_FIELD_NUMBER: _ClassVar[int]
    labels: _containers.RepeatedCompositeFieldContainer[_scene_graph_pb2.RoomLabel]
    usage: Usage
    def __init__(self, labels: _Optional[_Iterable[_Union[_scene_graph_pb2.RoomLabel, _Mapping]]] = ..., usage: _Optional[_Union[Usage, _Mapping]] = ...) -> None: ...

class JudgeAnswerRequest(_message.Message):
    __slots__ = ("question", "reference_answer", "extra_answers", "candidate_answer")
    QUESTION_FIELD_NUMBER: _ClassVar[int]
    REFERENCE_ANSWER_FIELD_NUMBER: _ClassVar[int]
    EXTRA_ANSWERS_FIELD_NUMBER: _ClassVar[int]
    CANDIDATE_ANSWER_FIELD_NUMBER: _ClassVar[int]
    question: str
    reference_answer: str
    extra_answers: _containers.RepeatedScalarFieldContainer[str]
    candidate_answer: str
    def __init__(self, question: _Optional[str] = ..., reference_answer: _Optional[str] = ..., extra_answers: _Optional[_Iterable[str]] = ..., candidate_answer: _Optional[str] = ...) -> None: ...

class JudgeAnswerResponse(_message.Message):
    __slots__ = ("score", "usage", "raw_response", "prompt", "rubric")
    SCORE_FIELD_NUMBER: _ClassVar[int]
    USAGE_FIELD_NUMBER: _ClassVar[int]
    RAW_RESPONSE_FIELD_NUMBER: _ClassVar[int]
    PROMPT_FIELD_NUMBER: _ClassVar[int]
    RUBRIC_FIELD_NUMBER: _ClassVar[int]
    score: int
    usage: Usage
    raw_response: str
    prompt: str
    rubric: JudgeRubric
    def __init__(self, score: _Optional[int] = ..., usage: _Optional[_Union[Usage, _Mapping]] = ..., raw_response: _Optional[str] = ..., prompt: _Optional[str] = ..., rubric: _Optional[_Union[JudgeRubric, str]] = ...) -> None: ...
