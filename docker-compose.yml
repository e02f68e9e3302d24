# gearvib distributed: Redis broker, PostgreSQL job store, the API and N workers.
#   export GEARVIB_API_KEYS=sha256:...   # from `gearvib keys new`: the API listens on the network
#   docker compose up --build --scale worker=4
services:
  redis:
    image: redis:7-alpine
    # Append-only, so that chunks queued when Redis restarts are still there afterwards.
    command: ["redis-server", "--save", "", "--appendonly", "yes", "--appendfsync", "everysec"]
    volumes:
      - redisdata:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10

  postgres:
    image: postgres:16-alpine
    environment:
      POSTGRES_USER: gearvib
      POSTGRES_PASSWORD: gearvib
      POSTGRES_DB: gearvib
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U gearvib -d gearvib"]
      interval: 5s
      timeout: 3s
      retries: 10

  api:
    build: .
    restart: unless-stopped
    command: ["gearvib", "serve", "--host", "0.0.0.0", "--port", "8000"]
    environment: &gearvib-env
      GEARVIB_BROKER_URL: redis://redis:6379/0
      GEARVIB_DATABASE_URL: postgresql+psycopg://gearvib:gearvib@postgres:5432/gearvib
      GEARVIB_TASK_SOFT_TIME_LIMIT_S: "3600"
      GEARVIB_TASK_HARD_TIME_LIMIT_S: "3900"
      GEARVIB_API_KEYS: ${GEARVIB_API_KEYS:?set GEARVIB_API_KEYS (gearvib keys new) - the API listens on the network}
    ports:
      - "8000:8000"
    depends_on:
      redis:
        condition: service_healthy
      postgres:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/health')"]
      interval: 10s
      timeout: 5s
      retries: 10

  worker:
    build: .
    # `gearvib worker` restarts its Celery node itself; this restarts the container if the
    # supervisor itself ends (an out-of-memory kill, say).
    restart: unless-stopped
    command: ["gearvib", "worker", "--concurrency", "2"]
    environment: *gearvib-env
    depends_on:
      redis:
        condition: service_healthy
      postgres:
        condition: service_healthy
    healthcheck:
      test: ["CMD-SHELL", "celery -A worker.celery_app inspect ping -d celery@$$HOSTNAME --timeout 5 || exit 1"]
      interval: 30s
      timeout: 10s
      retries: 5

volumes:
  pgdata:
  redisdata:
