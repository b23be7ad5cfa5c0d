# lanegeo container image: multi-stage from debian:bookworm.
#   builder  the Debian packages of cmake/debian-packages.txt (the one list the Makefile
#            also installs) and a CMake Release build of lanegeo-service and lanegeo
#   runtime  debian:bookworm + only the runtime libraries of docker/runtime-packages.txt,
#            the two binaries, config and Fast DDS profiles; runs as user lanegeo
#
# Build from the repository root (the context is the root; docker/Dockerfile.dockerignore
# and .dockerignore keep build*/ and .git out of it):
#   docker build -f docker/Dockerfile -t lanegeo .
#   podman build --format docker -f docker/Dockerfile -t lanegeo .   (docker format keeps
#                                                                      the HEALTHCHECK)
# docker/smoke-test.sh builds and runs it on a machine without registry access.

FROM debian:bookworm AS builder
ENV DEBIAN_FRONTEND=noninteractive
# APT: the host's Debian sources when docker/smoke-test.sh copied them in (same mirror as
# the host), else the base image's own.
COPY docker/apt-sources/ /tmp/apt-sources/
COPY docker/use-apt-sources.sh /usr/local/sbin/
RUN use-apt-sources.sh /tmp/apt-sources
# The package list first and alone, so this layer is reused until the list changes.
COPY cmake/debian-packages.txt cmake/install-deps.sh /src/cmake/
RUN sh /src/cmake/install-deps.sh && rm -rf /var/lib/apt/lists/*

COPY CMakeLists.txt /src/
COPY cmake/ /src/cmake/
COPY idl/ /src/idl/
COPY lib/ /src/lib/
COPY service/ /src/service/
COPY clients/ /src/clients/
COPY config/ /src/config/
RUN cmake -S /src -B /src/build -DCMAKE_BUILD_TYPE=Release \
      -DLANEGEO_BUILD_TESTS=OFF -DLANEGEO_BUILD_BENCHMARKS=OFF \
 && cmake --build /src/build -j2 --target lanegeo-service lanegeo \
 && strip /src/build/bin/lanegeo-service /src/build/bin/lanegeo
# The runtime list must be exactly the packages owning the libraries the binaries link.
COPY docker/runtime-deps.sh docker/runtime-packages.txt /src/docker/
RUN sh /src/docker/runtime-deps.sh --check /src/docker/runtime-packages.txt \
      /src/build/bin/lanegeo-service /src/build/bin/lanegeo

FROM debian:bookworm AS runtime
ENV DEBIAN_FRONTEND=noninteractive
COPY docker/apt-sources/ /tmp/apt-sources/
COPY docker/use-apt-sources.sh /usr/local/sbin/
COPY docker/runtime-packages.txt /tmp/
RUN use-apt-sources.sh /tmp/apt-sources \
 && apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends $(sed -e 's/#.*//' /tmp/runtime-packages.txt) \
 && rm -rf /var/lib/apt/lists/* /tmp/apt-sources /tmp/runtime-packages.txt

# Non-root user; fixed uid/gid so volume permissions and Fast DDS shared-memory peers
# (which must run as the same uid) are predictable.
RUN groupadd --system --gid 10001 lanegeo \
 && useradd --system --uid 10001 --gid lanegeo --home-dir /var/lib/lanegeo --create-home \
      --shell /usr/sbin/nologin lanegeo \
 && mkdir -p /maps /etc/lanegeo/fastdds

COPY --from=builder /src/build/bin/lanegeo-service /src/build/bin/lanegeo /usr/local/bin/
COPY docker/entrypoint.sh /usr/local/bin/lanegeo-entrypoint
COPY docker/healthcheck.sh /usr/local/bin/lanegeo-healthcheck
COPY config/lanegeo.yaml /etc/lanegeo/lanegeo.yaml
COPY config/fastdds/ /etc/lanegeo/fastdds/
COPY docker/fastdds/ /etc/lanegeo/fastdds/
# Fail the build here, not at start-up, if a library is missing.
RUN ! ldd /usr/local/bin/lanegeo-service /usr/local/bin/lanegeo | grep 'not found' \
 && lanegeo --help > /dev/null

# Maps are mounted read-only at /maps, the directory config/lanegeo.yaml allows load_map
# to read from. The DDS profile defaults to the loopback-only one (safe by default, for
# --network=host next to ROS 2 nodes using the same file); docker/compose.yaml sets the
# UDP profile for traffic between containers.
VOLUME ["/maps"]
# ROS_DOMAIN_ID (and LANEGEO_NAMESPACE when set) are read by the entry point and by the
# health check alike, so both always look at the same service.
ENV LANEGEO_DDS_PROFILE=/etc/lanegeo/fastdds/loopback.xml \
    ROS_DOMAIN_ID=0
USER lanegeo
WORKDIR /var/lib/lanegeo

# Healthy = the service answers on lanegeo/status within 5 s with a state other than LOST
# (`lanegeo status --timeout-ms 5000`, docker/healthcheck.sh).
HEALTHCHECK --interval=30s --timeout=10s --start-period=30s --retries=3 \
  CMD ["lanegeo-healthcheck"]
# lanegeo-service --config /etc/lanegeo/lanegeo.yaml --domain $ROS_DOMAIN_ID [ARGS...]
ENTRYPOINT ["lanegeo-entrypoint"]
