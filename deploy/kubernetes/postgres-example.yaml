# A single PostgreSQL for trying gridsweep-replicated.yaml: one pod, one
# volume, no replication or backups. In production a managed database (or an
# operator such as CloudNativePG) is the usual choice; point the Secret's uri
# at it instead. The password is the one in the gridsweep-store Secret.
apiVersion: v1
kind: Service
metadata:
  name: gridsweep-postgres
  labels: {app.kubernetes.io/name: gridsweep-postgres}
spec:
  selector: {app.kubernetes.io/name: gridsweep-postgres}
  ports:
    - {name: postgres, port: 5432, targetPort: postgres}
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: gridsweep-postgres
  labels: {app.kubernetes.io/name: gridsweep-postgres}
spec:
  serviceName: gridsweep-postgres
  replicas: 1
  selector:
    matchLabels: {app.kubernetes.io/name: gridsweep-postgres}
  template:
    metadata:
      labels: {app.kubernetes.io/name: gridsweep-postgres}
    spec:
      securityContext: {fsGroup: 999}
      containers:
        - name: postgres
          image: docker.io/library/postgres:15-bookworm
          env:
            - {name: POSTGRES_USER, value: gridsweep}
            - {name: POSTGRES_DB, value: gridsweep}
            - name: POSTGRES_PASSWORD
              valueFrom:
                secretKeyRef: {name: gridsweep-store, key: password}
            - {name: PGDATA, value: /var/lib/postgresql/data/pgdata}
          ports:
            - {name: postgres, containerPort: 5432}
          readinessProbe:
            exec: {command: ["pg_isready", "-U", "gridsweep", "-d", "gridsweep"]}
            periodSeconds: 5
          resources:
            requests: {cpu: 500m, memory: 512Mi}
            limits: {cpu: "2", memory: 2Gi}
          volumeMounts:
            - {name: data, mountPath: /var/lib/postgresql/data}
  volumeClaimTemplates:
    - metadata: {name: data}
      spec:
        accessModes: [ReadWriteOnce]
        resources:
          requests: {storage: 10Gi}
