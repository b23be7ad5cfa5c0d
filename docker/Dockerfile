# lanegeo container image: multi-stage from debian:bookworm.
#   builder  the Debian packages of cmake/debian-packages.txt (the one list the Makefile
#            also installs) and a CMake Release build of lanegeo-service and lanegeo
#   runtime  debian:bookworm + only the runtime libraries of docker/runtime-packages.txt,
#            the two binaries, config and Fast DDS profiles; runs as user lanegeo
#
# Build from the repository root (the context is the root; docker/Dockerfile.dockerignore
# keeps build*/ and .git out of it; honoured by podman/buildah and Docker BuildKit, which
# also provides the RUN cache mount below):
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
# ccache's directory is a cache mount kept by the builder between image builds, so a
# rebuild compiles only sources it has not seen (by content: a fresh clone hits too). Only
# the stripped binaries leave the build tree, in /out.
ENV CCACHE_DIR=/ccache
RUN --mount=type=cache,target=/ccache,id=lanegeo-ccache,sharing=locked \
    cmake -S /src -B /src/build -DCMAKE_BUILD_TYPE=Release \
      -DLANEGEO_BUILD_TESTS=OFF -DLANEGEO_BUILD_BENCHMARKS=OFF \
 && cmake --build /src/build -j2 --target lanegeo-service lanegeo \
 && mkdir -p /out \
 && cp /src/build/bin/lanegeo-service /src/build/bin/lanegeo /usr/bin/fast-discovery-server /out/ \
 && strip /out/lanegeo-service /out/lanegeo
# The runtime list must be exactly the packages owning the libraries the binaries link.
COPY docker/runtime-deps.sh docker/runtime-packages.txt /src/docker/
# fast-discovery-server (Debian fastdds-tools, for a fleet's discovery server container)
# links only libraries of that list as well: the check covers it.
RUN sh /src/docker/runtime-deps.sh --check /src/docker/runtime-packages.txt \
      /out/lanegeo-service /out/lanegeo /out/fast-discovery-server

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
 && mkdir -p /maps /etc/lanegeo/fastdds \
 && chown lanegeo:lanegeo /maps

COPY --from=builder /out/lanegeo-service /out/lanegeo /out/fast-discovery-server /usr/local/bin/
COPY docker/discovery-profile.sh /usr/local/bin/lanegeo-discovery-profile
COPY docker/discovery-env.sh /usr/local/lib/lanegeo/discovery-env.sh
COPY docker/entrypoint.sh /usr/local/bin/lanegeo-entrypoint
COPY docker/healthcheck.sh /usr/local/bin/lanegeo-healthcheck
COPY docker/demo.sh /usr/local/bin/lanegeo-demo
# config/ as /etc/lanegeo/: lanegeo.yaml and fastdds/*.xml (loopback.xml, ...), plus the
# container profile docker/fastdds/container-udp.xml.
COPY config/ /etc/lanegeo/
COPY docker/fastdds/ /etc/lanegeo/fastdds/
# Fail the build here, not at start-up, if a library is missing.
RUN ! ldd /usr/local/bin/lanegeo-service /usr/local/bin/lanegeo /usr/local/bin/fast-discovery-server | grep 'not found' \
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
