# The grader scaled out: web, queue workers, Redis as broker, PostgreSQL for the state.
# docs/scale-out.md explains each part.  Not run here (no Docker engine on the machines
# this was written on): see the doc for what was checked instead.
#
#   cp deploy/grader.env.example deploy/grader.env   # then set the two secrets in it
#   docker compose -f deploy/compose.yaml up --build --scale worker=3
#
# A GPU machine runs the same worker service with the GPU passed in (see gpu-worker).

x-grader: &grader
  build:
    context: ..
    args:
      EXTRAS: scale
  image: shgrader:latest
  env_file: grader.env
  environment:
    DATABASE_URL: postgresql+psycopg://grader:grader@postgres:5432/grader
    GRADER_BROKER_URL: redis://redis:6379/0
  depends_on:
    postgres:
      condition: service_healthy
    redis:
      condition: service_healthy
  restart: unless-stopped

services:
  web:
    <<: *grader
    command: ["python", "-m", "app", "--host", "0.0.0.0", "--port", "8000"]
    ports:
      - "8000:8000"

  worker:
    <<: *grader
    # One process, GRADER_WORKERS grading processes (one EGL context each).
    command: ["python", "-m", "app.worker"]
    healthcheck:
      disable: true  # the image's HEALTHCHECK is the web's /healthz
    stop_grace_period: 30s  # a warm shutdown finishes the jobs it holds

  # On a host with an NVIDIA GPU and the container toolkit: the engine's EGL context
  # picks the GPU.  Start it with `--profile gpu`.
  gpu-worker:
    <<: *grader
    profiles: ["gpu"]
    command: ["python", "-m", "app.worker"]
    healthcheck:
      disable: true
    environment:
      DATABASE_URL: postgresql+psycopg://grader:grader@postgres:5432/grader
      GRADER_BROKER_URL: redis://redis:6379/0
      NVIDIA_DRIVER_CAPABILITIES: graphics,compute,utility
    deploy:
      resources:
        reservations:
          devices:
            - driver: nvidia
              count: 1
              capabilities: [gpu]

  redis:
    image: redis:7
    # The broker's queue must survive a restart of Redis: append-only file on.
    command: ["redis-server", "--appendonly", "yes"]
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      retries: 10
    restart: unless-stopped

  postgres:
    image: postgres:16
    environment:
      POSTGRES_USER: grader
      POSTGRES_PASSWORD: grader
      POSTGRES_DB: grader
    volumes:
      - postgres-data:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "grader"]
      interval: 5s
      retries: 10
    restart: unless-stopped

volumes:
  redis-data:
  postgres-data:
