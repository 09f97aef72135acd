# Mapping and memory are CPU-bound (TSDF, scene graph, SigLIP): scale them on CPU.
# Note: a session lives in one replica, and a gRPC client keeps one HTTP/2 connection per
# replica it reached, so new replicas take new orchestrator connections (new episodes), not
# running sessions.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: mapping
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: mapping
  minReplicas: 1
  maxReplicas: 8
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: memory
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: memory
  minReplicas: 1
  maxReplicas: 8
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
---
# The planner is stateless and waits on a VLM API, so it needs little CPU per call: scale it
# separately, on a low CPU target, with a higher ceiling.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: planner
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: planner
  minReplicas: 1
  maxReplicas: 16
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 40
