"""GraphEQA-rs from Python: ask the orchestrator, stream episodes, serve environments.

    from grapheqa import Client
    result = Client("http://127.0.0.1:50050").ask("Where is the couch?", choices=["a", "b"])

`grapheqa.env` serves an `EnvironmentService` from a Python class (`ReplayEnvironment`,
`HabitatEnvironment`, or your robot).
"""

from grapheqa.client import (
    Client,
    EpisodeError,
    Event,
    Failed,
    Finished,
    MapUpdated,
    PlannerDecided,
    Result,
    StepStarted,
    TrajectoryExecuted,
)
from grapheqa.security import Security

__all__ = [
    "Client",
    "EpisodeError",
    "Event",
    "Failed",
    "Finished",
    "MapUpdated",
    "PlannerDecided",
    "Result",
    "Security",
    "StepStarted",
    "TrajectoryExecuted",
]
