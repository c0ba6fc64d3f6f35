# The nginx front (Debian 12's nginx with docker/nginx.conf). From the repository root:
#   docker build -f docker/nginx.Dockerfile -t sketchlift-nginx .
FROM debian:12-slim
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends nginx \
 && rm -rf /var/lib/apt/lists/*
COPY docker/nginx.conf /etc/sketchlift/nginx.conf
EXPOSE 8080
STOPSIGNAL SIGQUIT
CMD ["nginx", "-c", "/etc/sketchlift/nginx.conf", "-g", "daemon off;"]
