# syntax=docker/dockerfile:1
# One image for the API, the Celery workers and the one-off migration. Three stages:
#   frontend  npm ci, then the sources (node_modules is never overwritten), then vite build
#   wheel     the dmhub wheel with the migrations and the built web interface inside (dmhub/frontend_dist)
#   runtime   runtime dependencies only, from the hashed lock (pip --require-hashes), then the wheel
#             without dependencies; no compilers, no dev tools, runs as an unprivileged user.
# The build context is filtered by .dockerignore (no .venv, var/, node_modules, dist, .git, caches).

FROM node:20-bookworm-slim AS frontend
WORKDIR /src/frontend
COPY frontend/package.json frontend/package-lock.json ./
RUN npm ci --no-audit --no-fund
COPY frontend/index.html frontend/vite.config.ts frontend/tsconfig.json ./
COPY frontend/src/ ./src/
RUN npm run build

FROM python:3.11-slim-bookworm AS wheel
WORKDIR /src
COPY backend/ backend/
COPY --from=frontend /src/frontend/dist backend/dmhub/frontend_dist
# Our own code only (--no-deps); the build backend is fetched into an isolated, throw-away environment.
RUN pip wheel --no-cache-dir --no-deps -w /wheels ./backend

FROM python:3.11-slim-bookworm AS runtime
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1 \
    DMHUB_VAR_DIR=/var/lib/dmhub DMHUB_BLOB_DIR=/var/lib/dmhub/blobs DMHUB_HOST=0.0.0.0 \
    BROWSER_PATH=/usr/bin/chromium
# Chromium renders vector figures; Pango/HarfBuzz and fonts are WeasyPrint's (document PDFs).
RUN apt-get update && apt-get install -y --no-install-recommends chromium fonts-noto-cjk fonts-dejavu-core \
    libpango-1.0-0 libpangoft2-1.0-0 libharfbuzz-subset0 \
    && rm -rf /var/lib/apt/lists/*
COPY requirements.txt /tmp/requirements.txt
RUN pip install --require-hashes --only-binary=:all: -r /tmp/requirements.txt && rm /tmp/requirements.txt
COPY --from=wheel /wheels/ /tmp/wheels/
RUN pip install --no-deps --no-index /tmp/wheels/dmhub-*.whl && rm -rf /tmp/wheels
RUN useradd --system --uid 10001 --home-dir /var/lib/dmhub --shell /usr/sbin/nologin dmhub \
    && mkdir -p /var/lib/dmhub/blobs && chown -R dmhub:dmhub /var/lib/dmhub
USER dmhub
WORKDIR /var/lib/dmhub
VOLUME ["/var/lib/dmhub/blobs"]
EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=5s --start-period=20s \
    CMD python -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=4)"
CMD ["dmhub", "serve"]
