# gridsweep as three stateless replicas on one PostgreSQL database (issue 21):
# any replica answers any route, async plans are a queue in the database, so
# rollouts and node losses cost no plan. The DSN and password come from the
# Secret below (replace its values, or create it with kubectl); the database
# itself is a managed one as a rule, or postgres-example.yaml for a trial.
apiVersion: v1
kind: Secret
metadata:
  name: gridsweep-store
  labels: {app.kubernetes.io/name: gridsweep}
type: Opaque
stringData:
  # No password in the URI: it is read from the file below, never logged.
  uri: postgresql://gridsweep@gridsweep-postgres:5432/gridsweep?sslmode=prefer
  password: change-me
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: gridsweep
  labels: {app.kubernetes.io/name: gridsweep}
spec:
  replicas: 3
  # A new pod must be ready before an old one goes; an old one gives its
  # claimed plans back to the queue when it drains.
  strategy:
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 0, maxSurge: 1}
  selector:
    matchLabels: {app.kubernetes.io/name: gridsweep}
  template:
    metadata:
      labels: {app.kubernetes.io/name: gridsweep}
    spec:
      terminationGracePeriodSeconds: 30
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels: {app.kubernetes.io/name: gridsweep}
        - maxSkew: 1
          topologyKey: topology.kubernetes.io/zone
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels: {app.kubernetes.io/name: gridsweep}
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: gridsweep
          image: registry.example.com/gridsweep:0.1.0
          args: ["--workers", "2", "--queue", "64", "--log-format", "json"]
          env:
            - name: GRIDSWEEP_STORE
              valueFrom:
                secretKeyRef: {name: gridsweep-store, key: uri}
            - {name: GRIDSWEEP_STORE_PASSWORD_FILE, value: /run/secrets/gridsweep/password}
          ports:
            - {name: http, containerPort: 8080}
          # /readyz is 503 while the database does not answer: the pod leaves
          # the Service and comes back by itself. Liveness stays on /healthz, so
          # a database outage never restarts the pods.
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          startupProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 2
            failureThreshold: 30
          resources:
            requests: {cpu: "1", memory: 256Mi}
            limits: {cpu: "2", memory: 1Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: store-password, mountPath: /run/secrets/gridsweep, readOnly: true}
      volumes:
        - name: store-password
          secret:
            secretName: gridsweep-store
            items: [{key: password, path: password}]
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: gridsweep
  labels: {app.kubernetes.io/name: gridsweep}
spec:
  minAvailable: 2
  selector:
    matchLabels: {app.kubernetes.io/name: gridsweep}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: gridsweep
  labels: {app.kubernetes.io/name: gridsweep}
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: gridsweep}
  minReplicas: 3
  maxReplicas: 12
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
---
apiVersion: v1
kind: Service
metadata:
  name: gridsweep
  labels: {app.kubernetes.io/name: gridsweep}
spec:
  selector: {app.kubernetes.io/name: gridsweep}
  ports:
    - {name: http, port: 80, targetPort: http}
