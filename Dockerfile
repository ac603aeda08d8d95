# One image for the API and the Celery workers: the frontend is built first, then the backend installed.
FROM node:20-bookworm-slim AS frontend
WORKDIR /src/frontend
COPY frontend/package.json frontend/package-lock.json ./
RUN npm ci --no-audit --no-fund
COPY frontend/ ./
RUN npm run build

FROM python:3.11-slim-bookworm AS app
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 \
    DMHUB_VAR_DIR=/var/lib/dmhub DMHUB_BLOB_DIR=/var/lib/dmhub/blobs DMHUB_HOST=0.0.0.0 \
    BROWSER_PATH=/usr/bin/chromium
RUN apt-get update && apt-get install -y --no-install-recommends chromium fonts-noto-cjk fonts-dejavu-core \
    libpango-1.0-0 libpangoft2-1.0-0 libharfbuzz-subset0 \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY requirements.lock ./
RUN pip install --no-cache-dir -r requirements.lock
COPY backend/ backend/
COPY migrations/ migrations/
RUN pip install --no-cache-dir --no-deps -e backend
COPY --from=frontend /src/frontend/dist frontend/dist
RUN useradd --system --home /var/lib/dmhub dmhub && mkdir -p /var/lib/dmhub/blobs && chown -R dmhub /var/lib/dmhub
USER dmhub
EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=5s CMD python -c "import urllib.request,sys; urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=4)"
CMD ["dmhub", "serve"]
