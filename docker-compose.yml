# A real deployment: PostgreSQL + Redis + a one-off migration + the API + Celery workers.
# Set DMHUB_SECRET_KEY and POSTGRES_PASSWORD in the environment or an .env file before `docker compose up`
# (compose refuses to start without them: no secret is written here).
# Health: postgres/redis answer their own probes; `api` is healthy when /readyz answers 200 (it says
# "degraded" but stays in service when no worker is alive); `worker` is healthy while its heartbeat is
# live in Redis (`dmhub worker-health`).
name: dmhub

x-dmhub-env: &dmhub-env
  DMHUB_ENVIRONMENT: production
  DMHUB_DATABASE_URL: postgresql://dmhub:${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD}@postgres:5432/dmhub
  DMHUB_REDIS_URL: redis://redis:6379/0
  DMHUB_JOB_BACKEND: celery
  DMHUB_BLOB_DIR: /var/lib/dmhub/blobs
  DMHUB_SECRET_KEY: ${DMHUB_SECRET_KEY:?set DMHUB_SECRET_KEY to a random string of 32+ characters}
  BROWSER_PATH: /usr/bin/chromium

services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: dmhub
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD}
      POSTGRES_DB: dmhub
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U dmhub -d dmhub"]
      interval: 5s
      timeout: 5s
      retries: 20

  redis:
    image: redis:7
    command: ["redis-server", "--appendonly", "yes"]
    volumes:
      - redisdata:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 20

  migrate:
    build: .
    image: dmhub:latest
    command: ["dmhub", "migrate"]
    environment: *dmhub-env
    depends_on:
      postgres:
        condition: service_healthy
    restart: "no"

  api:
    image: dmhub:latest
    command: ["dmhub", "serve", "--host", "0.0.0.0", "--port", "8000"]
    environment: *dmhub-env
    ports:
      - "127.0.0.1:8000:8000"
    volumes:
      - blobs:/var/lib/dmhub/blobs
    depends_on:
      migrate:
        condition: service_completed_successfully
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=4)"]
      interval: 15s
      timeout: 5s
      retries: 10
      start_period: 20s

  worker:
    image: dmhub:latest
    command: ["dmhub", "worker", "--concurrency", "2"]
    environment: *dmhub-env
    volumes:
      - blobs:/var/lib/dmhub/blobs
    depends_on:
      migrate:
        condition: service_completed_successfully
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "dmhub", "worker-health"]
      interval: 15s
      timeout: 5s
      retries: 3
      start_period: 30s

volumes:
  pgdata:
  redisdata:
  blobs:
