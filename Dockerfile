# The grading service: slim Python, Mesa's EGL with the llvmpipe software renderer.
FROM python:3.11-slim

RUN apt-get update \
 && apt-get install -y --no-install-recommends libegl1 libegl-mesa0 libgl1-mesa-dri glslang-tools curl \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /srv/grader
COPY pyproject.toml README.md ./
COPY grader ./grader
COPY app ./app
COPY shaders ./shaders
COPY examples ./examples
# EXTRAS=scale adds PostgreSQL, Celery and Redis clients (deploy/compose.yaml builds it so).
ARG EXTRAS=""
RUN pip install --no-cache-dir ".${EXTRAS:+[$EXTRAS]}"

RUN useradd --create-home --uid 10001 grader && mkdir -p /data && chown grader /data
USER grader
ENV GRADER_DATA_DIR=/data
VOLUME ["/data"]
EXPOSE 8000

HEALTHCHECK --interval=30s --timeout=5s --start-period=30s --retries=3 \
  CMD curl -fsS http://127.0.0.1:8000/healthz || exit 1

CMD ["python", "-m", "app", "--host", "0.0.0.0", "--port", "8000"]
