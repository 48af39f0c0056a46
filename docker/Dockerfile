# perceptd in a container: Debian 12, dependencies from scripts/bootstrap,
# built and installed under /opt/percept.
#   docker build -f docker/Dockerfile -t percept .
#   docker run --rm percept --help
#   docker run --rm percept --sim --duration 5
FROM debian:12

# scripts/bootstrap runs apt-get as root; sudo is not needed here.
COPY scripts/bootstrap /src/scripts/bootstrap
RUN /src/scripts/bootstrap && rm -rf /var/lib/apt/lists/*

COPY . /src
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
          -DPERCEPT_BUILD_TESTS=OFF -DPERCEPT_BUILD_BENCH=OFF \
 && cmake --build /build --parallel \
 && cmake --install /build --prefix /opt/percept \
 && rm -rf /build

# The installed perceptd with its installed config; it finds its models,
# percept-avrsim and the firmware under /opt/percept from any folder.
ENV PATH=/opt/percept/bin:$PATH
WORKDIR /
ENTRYPOINT ["/opt/percept/bin/perceptd", "--config", "/opt/percept/share/percept/perceptd.yaml"]
