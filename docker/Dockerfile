# mapcomm in a container: mapcomm-actor (rover) and mapcomm-sensor (drone) over Fast DDS.
#
# Built from Debian 12 packages only (nothing else is downloaded):
#   docker build -f docker/Dockerfile -t mapcomm:latest .
# docker-compose.yml builds it the same way; docs/deployment.md explains how to run it.
#
# Two stages:
#   build   - the packages of scripts/install-deps less the host-only tools (tshark,
#             docker-compose, the plotting packages, the Python module's), the source, a Release
#             build of the programs;
#   runtime - debian:bookworm plus only the shared libraries the programs link (found with ldd
#             in the build stage), the programs, the DDS profiles and the scenarios.
# Layout in both stages (the build bakes /opt/mapcomm/config/dds/loopback.xml in as the default
# profile, so the runtime stage keeps the same paths):
#   /opt/mapcomm/bin/         mapcomm-actor, mapcomm-sensor, mapcomm-run, mapcomm-simulate
#   /opt/mapcomm/config/dds/  loopback.xml, two-host.xml, shm.xml
#   /opt/mapcomm/scenarios/   the shipped scenarios, maps and codebooks (docker-compose.yml
#                             mounts the host's scenarios/ over it)
#   /opt/mapcomm/results/     where results go (mount a host folder here)
# The working directory is /opt/mapcomm, so the repository's relative paths work as on the host:
#   mapcomm-actor --scenario scenarios/mars/scenario.yaml --profile config/dds/two-host.xml ...

ARG DEBIAN_IMAGE=debian:bookworm

FROM ${DEBIAN_IMAGE} AS build
ARG DEBIAN_FRONTEND=noninteractive
# Keep in step with scripts/install-deps (tests/docker/dockerfile_packages.sh checks that the
# lists agree and names the host-only packages left out).
RUN apt-get update -q \
 && apt-get install -y -q --no-install-recommends \
      build-essential cmake pkg-config python3 iproute2 nftables \
      libeigen3-dev libopencv-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev \
      libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools libssl-dev openssl \
      cyclonedds-dev cyclonedds-tools \
      libgtest-dev libgmock-dev libbenchmark-dev \
      libgdal-dev coinor-libipopt-dev \
      libcpp-httplib-dev libgif-dev zlib1g-dev \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /opt/mapcomm
COPY . /opt/mapcomm
# The programs only: the tests and benchmarks run on the host (scripts/test), not in the image.
ARG BUILD_JOBS=
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMAPCOMM_BUILD_TESTS=OFF -DMAPCOMM_BUILD_BENCH=OFF \
 && cmake --build build -j "${BUILD_JOBS:-$(nproc)}" --target mapcomm-actor mapcomm-sensor mapcomm-run mapcomm-simulate \
 && mkdir -p /opt/mapcomm/bin \
 && cp build/bin/mapcomm-actor build/bin/mapcomm-sensor build/bin/mapcomm-run build/bin/mapcomm-simulate /opt/mapcomm/bin/ \
 && strip /opt/mapcomm/bin/* \
 && build/bin/mapcomm-actor --help > /dev/null
# The Debian packages that own the shared libraries the programs link directly (NEEDED): the
# runtime stage installs these, and apt brings in their own dependencies.
RUN set -e; cd /opt/mapcomm/bin; \
    for soname in $(readelf -d ./* | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | sort -u); do \
      lib=$(ldd ./* | awk -v s="$soname" '$1 == s && $3 ~ /^\// { print $3; exit }'); \
      [ -n "$lib" ] || { echo "ldd does not resolve $soname" >&2; exit 1; }; \
      dpkg-query -S "$lib" 2>/dev/null || dpkg-query -S "/usr$lib" 2>/dev/null || dpkg-query -S "${lib#/usr}" 2>/dev/null \
        || { echo "no Debian package owns $lib" >&2; exit 1; }; \
    done > /tmp/owners; \
    cut -d: -f1 /tmp/owners | tr ',' '\n' | tr -d ' ' | sort -u > /opt/mapcomm/runtime-packages.txt; \
    echo "runtime packages:" $(cat /opt/mapcomm/runtime-packages.txt)

FROM ${DEBIAN_IMAGE} AS runtime
ARG DEBIAN_FRONTEND=noninteractive
COPY --from=build /opt/mapcomm/runtime-packages.txt /opt/mapcomm/runtime-packages.txt
RUN apt-get update -q \
 && xargs -a /opt/mapcomm/runtime-packages.txt apt-get install -y -q --no-install-recommends \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /opt/mapcomm/bin/ /opt/mapcomm/bin/
COPY config/dds/ /opt/mapcomm/config/dds/
COPY scenarios/ /opt/mapcomm/scenarios/
# Fails the build if a library is missing from the runtime stage.
RUN /opt/mapcomm/bin/mapcomm-actor --help > /dev/null && /opt/mapcomm/bin/mapcomm-sensor --help > /dev/null \
 && mkdir -p /opt/mapcomm/results
ENV PATH=/opt/mapcomm/bin:${PATH} \
    MAPCOMM_DDS_DOMAIN=0 \
    MAPCOMM_DDS_PROFILE=/opt/mapcomm/config/dds/loopback.xml
WORKDIR /opt/mapcomm
# No entry point: the command names the program (docker-compose.yml runs one per service).
CMD ["mapcomm-actor", "--help"]
