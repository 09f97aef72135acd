# grapheqa.v1.EnvironmentService: Deployment and Service.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: sim
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: sim
spec:
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: grapheqa
      app.kubernetes.io/component: sim
  template:
    metadata:
      labels:
        app.kubernetes.io/name: grapheqa
        app.kubernetes.io/component: sim
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: sim
          image: grapheqa
          args: ["serve", "sim", "--log-format", "json"]
          ports:
            - name: grpc
              containerPort: 50054
          env:
            - name: GRAPHEQA_CONFIG
              value: /etc/grapheqa/grapheqa.toml
            - name: GRAPHEQA_HEALTH_URL
              value: http://127.0.0.1:50054
            - name: OTEL_SERVICE_NAME
              value: grapheqa-sim
          envFrom:
            - configMapRef:
                name: grapheqa-env
            - secretRef:
                name: grapheqa-api-keys
                optional: true
          readinessProbe:
            grpc:
              port: 50054
              service: grapheqa.v1.EnvironmentService
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50054
            initialDelaySeconds: 10
            periodSeconds: 10
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi
          volumeMounts:
            - name: config
              mountPath: /etc/grapheqa
              readOnly: true
      volumes:
        - name: config
          configMap:
            name: grapheqa-config
---
apiVersion: v1
kind: Service
metadata:
  name: sim
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: sim
spec:
  selector:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: sim
  ports:
    - name: grpc
      port: 50054
      targetPort: grpc
      appProtocol: grpc
