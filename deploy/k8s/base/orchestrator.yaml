# grapheqa.v1.OrchestratorService: Deployment and Service.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: orchestrator
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: orchestrator
spec:
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: grapheqa
      app.kubernetes.io/component: orchestrator
  template:
    metadata:
      labels:
        app.kubernetes.io/name: grapheqa
        app.kubernetes.io/component: orchestrator
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: orchestrator
          image: grapheqa
          args: ["serve", "orchestrator", "--log-format", "json"]
          ports:
            - name: grpc
              containerPort: 50050
          env:
            - name: GRAPHEQA_CONFIG
              value: /etc/grapheqa/grapheqa.toml
            - name: GRAPHEQA_HEALTH_URL
              value: http://127.0.0.1:50050
            - name: OTEL_SERVICE_NAME
              value: grapheqa-orchestrator
          envFrom:
            - configMapRef:
                name: grapheqa-env
            - secretRef:
                name: grapheqa-api-keys
                optional: true
          readinessProbe:
            grpc:
              port: 50050
              service: grapheqa.v1.OrchestratorService
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50050
            initialDelaySeconds: 10
            periodSeconds: 10
          resources:
            requests:
              cpu: "250m"
              memory: 512Mi
            limits:
              cpu: "1"
              memory: 1Gi
          volumeMounts:
            - name: config
              mountPath: /etc/grapheqa
              readOnly: true
            - name: episodes
              mountPath: /var/lib/grapheqa/episodes
      volumes:
        - name: config
          configMap:
            name: grapheqa-config
        - name: episodes
          emptyDir: {}
---
apiVersion: v1
kind: Service
metadata:
  name: orchestrator
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: orchestrator
spec:
  selector:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: orchestrator
  ports:
    - name: grpc
      port: 50050
      targetPort: grpc
      appProtocol: grpc
