# Local cluster: replicas behind the nginx front (docker/nginx.conf), as in production.
#   docker compose -f docker/compose.yaml up --build --scale sketchlift=3
# nginx resolves `sketchlift` to every replica when it starts; after scaling up, restart
# it (docker compose restart nginx) to add the new ones.
services:
  sketchlift:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    environment:
      SKETCHLIFT_MAX_CONCURRENT_SOLVES: "2"
      SKETCHLIFT_QUEUE_SIZE: "16"
      SKETCHLIFT_DEADLINE: "30"
      SKETCHLIFT_PROBE_PORT: "8081"
      # SKETCHLIFT_API_KEY: change-me
      # SKETCHLIFT_CORS_ORIGINS: https://app.example.com
    expose: ["8080", "8081"]
    stop_grace_period: 40s
    read_only: true
    cap_drop: [ALL]
    deploy:
      resources:
        limits: { cpus: "2", memory: 3g }
  nginx:
    build:
      context: ..
      dockerfile: docker/nginx.Dockerfile
    ports: ["8080:8080"]
    depends_on: [sketchlift]
