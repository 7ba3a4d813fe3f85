# shipmotion on Debian 12 (bookworm), for users who do not run Debian: installs the
# packages of scripts/setup.sh, builds with warnings as errors and runs the test suite
# (scripts/test.sh; the browser test uses chromium).
#   docker build -t shipmotion .
#   docker run --rm -v "$PWD/out:/out" shipmotion shipmotion demo --out /out
FROM debian:bookworm

ARG DEBIAN_FRONTEND=noninteractive
# the same list as scripts/setup.sh's `packages` (keep the two in step)
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      build-essential cmake ninja-build libsimbody-dev libeigen3-dev libyaml-cpp-dev libgtest-dev \
      libbenchmark-dev chromium libnetcdf-dev pkg-config \
      nlohmann-json3-dev libcli11-dev libboost-dev pybind11-dev python3-dev python3-numpy \
      python3-pytest python3-matplotlib ccache \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /src/shipmotion
COPY . .
# setup.sh finds every package installed and only builds; test.sh then runs the suite
RUN BUILD_DIR=/src/shipmotion/build CMAKE_ARGS=-DSHIPMOTION_WERROR=ON bash scripts/test.sh \
 && cmake --install build --prefix /usr/local
ENV PYTHONPATH=/usr/local/lib/python3.11/site-packages
CMD ["shipmotion", "--help"]
