# Local cluster of replicas behind nothing but Docker's round robin:
#   docker compose -f docker/compose.yaml up --build --scale sketchlift=3
services:
  sketchlift:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    environment:
      SKETCHLIFT_MAX_CONCURRENT_SOLVES: "2"
      SKETCHLIFT_QUEUE_SIZE: "16"
      SKETCHLIFT_DEADLINE: "30"
      # SKETCHLIFT_API_KEY: change-me
      # SKETCHLIFT_CORS_ORIGINS: https://app.example.com
    ports:
      - "8080"
    stop_grace_period: 40s
    read_only: true
    cap_drop: [ALL]
    deploy:
      resources:
        limits: { cpus: "2", memory: 4g }
