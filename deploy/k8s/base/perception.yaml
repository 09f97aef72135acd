# grapheqa.v1.PerceptionService: Deployment and Service. Instance segmentation for cameras
# without a semantic sensor. It needs a model: put the ONNX file on the PersistentVolumeClaim
# grapheqa-models (created out of band, like the Secret grapheqa-api-keys), add a [perception]
# table to grapheqa.toml (deploy/perception.example.toml) and
# `[orchestrator.services] perception = "http://perception:50055"`, then scale it up; it has
# no replicas until then.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: perception
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: perception
spec:
  replicas: 0
  selector:
    matchLabels:
      app.kubernetes.io/name: grapheqa
      app.kubernetes.io/component: perception
  template:
    metadata:
      labels:
        app.kubernetes.io/name: grapheqa
        app.kubernetes.io/component: perception
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: perception
          image: grapheqa
          args: ["serve", "perception", "--log-format", "json"]
          ports:
            - name: grpc
              containerPort: 50055
          env:
            - name: GRAPHEQA_CONFIG
              value: /etc/grapheqa/grapheqa.toml
            - name: GRAPHEQA_HEALTH_URL
              value: http://127.0.0.1:50055
            - name: OTEL_SERVICE_NAME
              value: grapheqa-perception
          envFrom:
            - configMapRef:
                name: grapheqa-env
          readinessProbe:
            grpc:
              port: 50055
              service: grapheqa.v1.PerceptionService
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50055
            initialDelaySeconds: 10
            periodSeconds: 10
          # CPU inference; a GPU node pool adds `nvidia.com/gpu: 1` to the limits and
          # [onnx] execution_providers = ["cuda", "cpu"] with the onnxruntime-gpu library.
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "4"
              memory: 4Gi
          volumeMounts:
            - name: config
              mountPath: /etc/grapheqa
              readOnly: true
            - name: models
              mountPath: /var/lib/grapheqa/models
              readOnly: true
      volumes:
        - name: config
          configMap:
            name: grapheqa-config
        - name: models
          persistentVolumeClaim:
            claimName: grapheqa-models
            readOnly: true
---
# Stateless, so a ClusterIP: any pod answers any frame.
apiVersion: v1
kind: Service
metadata:
  name: perception
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: perception
spec:
  selector:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: perception
  ports:
    - name: grpc
      port: 50055
      targetPort: grpc
      appProtocol: grpc
