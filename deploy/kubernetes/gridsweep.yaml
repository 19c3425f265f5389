# gridsweep on Kubernetes: one replica (the plan store is a SQLite file on a
# ReadWriteOnce volume, so replicas would not share it), probes on /healthz
# (the process answers) and /readyz (the store is open and jobs are requeued),
# and a grace period longer than the server's drain (--grace-ms, 10 s).
# For several replicas on PostgreSQL: gridsweep-replicated.yaml.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: gridsweep-data
  labels: {app.kubernetes.io/name: gridsweep}
spec:
  accessModes: [ReadWriteOnce]
  resources:
    requests:
      storage: 5Gi
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: gridsweep
  labels: {app.kubernetes.io/name: gridsweep}
spec:
  replicas: 1
  # Recreate: the old pod must release the volume before the new one mounts it.
  strategy: {type: Recreate}
  selector:
    matchLabels: {app.kubernetes.io/name: gridsweep}
  template:
    metadata:
      labels: {app.kubernetes.io/name: gridsweep}
    spec:
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: gridsweep
          image: registry.example.com/gridsweep:0.1.0
          args: ["--workers", "2", "--queue", "64", "--log-format", "json"]
          env:
            - {name: GRIDSWEEP_DATA_DIR, value: /var/lib/gridsweep}
          ports:
            - {name: http, containerPort: 8080}
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
            failureThreshold: 3
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            initialDelaySeconds: 5
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          startupProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 2
            failureThreshold: 30
          resources:
            # Planning is CPU-bound: one core a worker; memory grows with map
            # size (a 512x512 map with 64 robots stays well under 512 MiB).
            requests: {cpu: "1", memory: 256Mi}
            limits: {cpu: "2", memory: 1Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: data, mountPath: /var/lib/gridsweep}
            # The root filesystem is read-only; SQLite may still need a temp dir.
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: gridsweep-data}
        - name: tmp
          emptyDir: {sizeLimit: 256Mi}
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
