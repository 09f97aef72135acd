# llama.cpp's OpenAI-compatible server (xllamacpp) on port 8080: Deployment and Service. One replica
# holds the model (~100 MB) and an 8192-token context; scale the planner, not this, for more
# episodes in flight only when the CPUs here keep up.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: local-model
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: local-model
spec:
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: grapheqa
      app.kubernetes.io/component: local-model
  template:
    metadata:
      labels:
        app.kubernetes.io/name: grapheqa
        app.kubernetes.io/component: local-model
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: local-model
          image: grapheqa-local-model
          args: ["--host", "0.0.0.0", "--port", "8080"]
          ports:
            - name: http
              containerPort: 8080
          env:
            # As many generation threads as the CPU limit (the node's count is the default).
            - name: LOCAL_LLM_N_THREADS
              valueFrom:
                resourceFieldRef:
                  containerName: local-model
                  resource: limits.cpu
          # llama-server's /health: 503 until the model is loaded, then 200, answered beside a
          # generation in flight (which takes minutes on a CPU).
          startupProbe:
            httpGet:
              path: /health
              port: http
            periodSeconds: 5
            failureThreshold: 60
          readinessProbe:
            httpGet:
              path: /health
              port: http
            periodSeconds: 10
          livenessProbe:
            httpGet:
              path: /health
              port: http
            periodSeconds: 20
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "4"
              memory: 2Gi
---
apiVersion: v1
kind: Service
metadata:
  name: local-model
  labels:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: local-model
spec:
  selector:
    app.kubernetes.io/name: grapheqa
    app.kubernetes.io/component: local-model
  ports:
    - name: http
      port: 8080
      targetPort: http
      appProtocol: http
