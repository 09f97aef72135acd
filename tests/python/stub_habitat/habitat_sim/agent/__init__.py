from habitat_sim.agent.agent import Agent, AgentConfiguration, AgentState, SixDOFPose

__all__ = ["Agent", "AgentConfiguration", "AgentState", "SixDOFPose"]
