# Two gridsweep replicas and PostgreSQL on one machine, behind nothing: each
# replica has its own port (8081, 8082) and answers every route for plans
# made on the other. `docker compose -f deploy/compose.yaml up --build`
# (or podman-compose). The password is a file, as in Kubernetes.
name: gridsweep
services:
  postgres:
    image: docker.io/library/postgres:15-bookworm
    environment:
      POSTGRES_USER: gridsweep
      POSTGRES_DB: gridsweep
      POSTGRES_PASSWORD_FILE: /run/secrets/store-password
    secrets: [store-password]
    volumes: [postgres-data:/var/lib/postgresql/data]
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "gridsweep", "-d", "gridsweep"]
      interval: 2s
      retries: 30
  replica-a: &replica
    build: {context: .., dockerfile: Dockerfile}
    image: gridsweep:0.1.0
    command: ["--workers", "1", "--log-format", "json"]
    environment:
      GRIDSWEEP_STORE: postgresql://gridsweep@postgres:5432/gridsweep
      GRIDSWEEP_STORE_PASSWORD_FILE: /run/secrets/store-password
    secrets: [store-password]
    depends_on:
      postgres: {condition: service_healthy}
    ports: ["8081:8080"]
  replica-b:
    <<: *replica
    ports: ["8082:8080"]
secrets:
  store-password:
    file: ./store-password.example
volumes:
  postgres-data:
