# "My robot is the environment": the robot (or a Habitat bridge) serves
# grapheqa.v1.EnvironmentService itself, so the simulator stays off and the orchestrator dials
# the robot. Set GRAPHEQA_ENVIRONMENT_URL in deploy/.env, e.g. http://192.0.2.10:50054, then:
#
#   docker compose -f deploy/compose.yaml -f deploy/compose.robot.yaml up
#
# The simulator only starts with `--profile sim`.
services:
  sim:
    profiles: ["sim"]
  orchestrator:
    environment:
      GRAPHEQA_ORCHESTRATOR__SERVICES__ENVIRONMENT: ${GRAPHEQA_ENVIRONMENT_URL:?set GRAPHEQA_ENVIRONMENT_URL to the robot's EnvironmentService URL}
