# grapheqa.v1.PlannerService: Deployment and Service.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: planner
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: planner
spec:
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: grapheqa
      app.kubernetes.io/component: planner
  template:
    metadata:
      labels:
        app.kubernetes.io/name: grapheqa
        app.kubernetes.io/component: planner
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: planner
          image: grapheqa
          args: ["serve", "planner", "--log-format", "json"]
          ports:
            - name: grpc
              containerPort: 50053
          env:
            - name: GRAPHEQA_CONFIG
              value: /etc/grapheqa/grapheqa.toml
            - name: GRAPHEQA_HEALTH_URL
              value: http://127.0.0.1:50053
            - name: OTEL_SERVICE_NAME
              value: grapheqa-planner
          envFrom:
            - configMapRef:
                name: grapheqa-env
            - secretRef:
                name: grapheqa-api-keys
                optional: true
          readinessProbe:
            grpc:
              port: 50053
              service: grapheqa.v1.PlannerService
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50053
            initialDelaySeconds: 10
            periodSeconds: 10
          resources:
            requests:
              cpu: "100m"
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 512Mi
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
  name: planner
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: planner
spec:
  selector:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: planner
  ports:
    - name: grpc
      port: 50053
      targetPort: grpc
      appProtocol: grpc
