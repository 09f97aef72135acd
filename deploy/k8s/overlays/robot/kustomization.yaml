# A single robot computer: every service on one node, one replica each, no autoscaling, and
# the orchestrator on the host network so it reaches the robot's EnvironmentService adapter
# on the host (127.0.0.1:50054). The simulator is removed.
#   kubectl label node <robot-node> grapheqa.io/robot=true
#   kubectl apply -k deploy/k8s/overlays/robot
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ../../base
patches:
  - target:
      kind: Deployment
    patch: |
      - op: add
        path: /spec/template/spec/nodeSelector
        value:
          grapheqa.io/robot: "true"
  - target:
      kind: Deployment
      name: orchestrator
    patch: |
      - op: add
        path: /spec/template/spec/hostNetwork
        value: true
      - op: add
        path: /spec/template/spec/dnsPolicy
        value: ClusterFirstWithHostNet
      - op: add
        path: /spec/template/spec/containers/0/env/-
        value:
          name: GRAPHEQA_ORCHESTRATOR__SERVICES__ENVIRONMENT
          value: http://127.0.0.1:50054
  - patch: |
      $patch: delete
      apiVersion: apps/v1
      kind: Deployment
      metadata:
        name: sim
  - patch: |
      $patch: delete
      apiVersion: v1
      kind: Service
      metadata:
        name: sim
  - patch: |
      $patch: delete
      apiVersion: autoscaling/v2
      kind: HorizontalPodAutoscaler
      metadata:
        name: mapping
  - patch: |
      $patch: delete
      apiVersion: autoscaling/v2
      kind: HorizontalPodAutoscaler
      metadata:
        name: memory
  - patch: |
      $patch: delete
      apiVersion: autoscaling/v2
      kind: HorizontalPodAutoscaler
      metadata:
        name: planner
