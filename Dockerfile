# syntax=docker/dockerfile:1
# advcoord service image: `make image` (Docker) or scripts/check-image.sh (buildah, no registry).
ARG BASE=python:3.11-slim-bookworm

FROM ${BASE} AS build
WORKDIR /src
COPY pyproject.toml constraints.txt README.md ./
COPY solvers ./solvers
COPY app ./app
RUN python3 -m venv /opt/venv \
    && /opt/venv/bin/pip install --no-cache-dir --upgrade pip==26.3 \
    && /opt/venv/bin/pip install --no-cache-dir -c constraints.txt . \
    && /opt/venv/bin/python -c "from solvers.sweep.warm import warm_up; warm_up()"

FROM ${BASE}
RUN useradd --create-home --uid 10001 --shell /usr/sbin/nologin advcoord
COPY --from=build /opt/venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    MPLCONFIGDIR=/tmp/matplotlib \
    PORT=8000 \
    UVICORN_WORKERS=1 \
    ADVCOORD_WORKERS=2 \
    ADVCOORD_JOB_STORE=/home/advcoord/data/jobs.sqlite3
USER 10001
WORKDIR /home/advcoord
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s --start-period=60s --retries=3 \
    CMD ["python3", "-c", "import sys, urllib.request; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=4).status != 200)"]
CMD ["sh", "-c", "exec uvicorn app.main:app --host 0.0.0.0 --port \"$PORT\" --workers \"$UVICORN_WORKERS\""]
