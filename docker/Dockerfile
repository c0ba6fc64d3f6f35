# sketchlift container image: build on Debian 12, run on a slim Debian 12 with only the
# runtime libraries. Build from the repository root:
#   docker build -f docker/Dockerfile -t sketchlift .
FROM debian:12 AS build
WORKDIR /src
COPY scripts/ scripts/
RUN SKETCHLIFT_SKIP_NPM=1 ./scripts/install-deps.sh
COPY . .
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DSKETCHLIFT_BUILD_TESTS=OFF -DSKETCHLIFT_BUILD_BENCH=OFF \
 && cmake --build /build --target sketchlift \
 && strip /build/server/sketchlift

FROM debian:12-slim
COPY docker/runtime-packages.txt /tmp/
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      $(grep -v '^#' /tmp/runtime-packages.txt) \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt \
 && useradd --system --uid 10001 --no-create-home sketchlift
COPY --from=build /build/server/sketchlift /usr/local/bin/sketchlift
COPY openapi.yaml /usr/share/sketchlift/openapi.yaml
USER 10001
# 8080 solves; 8081 the probe listener (/livez /readyz /metrics on their own threads).
EXPOSE 8080 8081
ENV SKETCHLIFT_HOST=0.0.0.0 SKETCHLIFT_PORT=8080 SKETCHLIFT_PROBE_PORT=8081
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/sketchlift"]
CMD ["serve", "--openapi", "/usr/share/sketchlift/openapi.yaml"]
