#!/usr/bin/env bash
# poly4 as an opencv_contrib module: builds a minimal OpenCV with this repository's modules/ as
# OPENCV_EXTRA_MODULES_PATH, runs opencv_test_poly4 (the GoogleTest suite on OpenCV's ts), and checks
# cv2.poly4 against the standalone Python package (python/ci/contrib_cv2_check.py).
#
# Usage: scripts/contrib_build.sh VERSION [--standalone]
#   VERSION: 5.1, 4.14 (pip's opencv-contrib-python sdist, which holds OpenCV and opencv_contrib) or 4.6
#   (Debian's source). --standalone also builds that OpenCV without poly4 (core, imgproc, flann and the
#   pose module), installs it, and builds and tests the standalone tree against it (not in CI: another
#   OpenCV build).
# Environment: POLY4_CONTRIB_DIR (default .deps/contrib): sources and builds, kept between runs;
#              POLY4_CONTRIB_TEST_FILTER: a --gtest_filter for opencv_test_poly4 (default: every test).
# Needs the standalone Python package installed for /usr/bin/python3 (scripts/test.sh does that first).
# The last line printed is the directory to put on PYTHONPATH for the cv2 it built.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
version=${1:?"usage: $0 5.1|4.14|4.6 [--standalone]"}
standalone=${2:-}
case "$version" in
  5.1) pip_version=5.1.0.95; pose_module=geometry ;;
  4.14) pip_version=4.14.0.94; pose_module=calib3d ;;
  4.6) pip_version=; pose_module=calib3d ;;
  *) echo "$0: unknown OpenCV version '$version' (5.1, 4.14 or 4.6)" >&2; exit 2 ;;
esac
work=${POLY4_CONTRIB_DIR:-$repo/.deps/contrib}/$version
mkdir -p "$work"
cd "$work"
now() { date +%s; }
t0=$(now)

# 1. the sources: OpenCV (and opencv_contrib, unused here) from pip's sdist, or Debian's 4.6
if [ ! -f source/CMakeLists.txt ]; then
  rm -rf source download
  if [ -n "$pip_version" ]; then
    # metadata generation of these sdists fails with scikit-build newer than 0.17.6
    echo 'scikit-build==0.17.6' > constraint.txt
    PIP_CONSTRAINT=$work/constraint.txt /usr/bin/python3 -m pip download --quiet --disable-pip-version-check \
      --no-deps --no-binary opencv-contrib-python -d download "opencv-contrib-python==$pip_version"
    tar -xzf download/opencv_contrib_python-"$pip_version".tar.gz -C download
    mv download/opencv_contrib_python-"$pip_version"/opencv source
  else
    if ! grep -rqsE '^deb-src|^Types:.*deb-src' /etc/apt/sources.list /etc/apt/sources.list.d/; then
      echo 'deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main' \
        > /etc/apt/sources.list.d/poly4-deb-src.list
    fi
    apt-get update -qq
    mkdir -p download
    (cd download && apt-get source -qq opencv)
    mv "$(find download -maxdepth 1 -type d -name 'opencv-4*' | head -1)" source
  fi
  rm -rf download
fi
t_sources=$(now)

# 2. a minimal OpenCV with poly4: the pose module and what it needs, Python, and ts (which needs
# imgcodecs, videoio and highgui) for opencv_test_poly4; no other module's tests; no IPP (its binaries
# are downloaded from GitHub), no OpenCL, no codecs or GUI back ends
# configure_opencv BUILD_DIR LOG MODULES [CMAKE_ARGS...]
configure_opencv() {
  local dir=$1 log=$2 modules=$3
  shift 3
  cmake -S source -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_LIST="$modules" \
    -DBUILD_EXAMPLES=OFF -DBUILD_DOCS=OFF -DBUILD_JAVA=OFF -DBUILD_opencv_apps=OFF -DENABLE_PRECOMPILED_HEADERS=OFF \
    -DWITH_IPP=OFF -DWITH_OPENCL=OFF -DWITH_ITT=OFF -DWITH_LAPACK=OFF -DWITH_PROTOBUF=OFF -DWITH_ADE=OFF \
    -DWITH_QUIRC=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF -DWITH_V4L=OFF -DWITH_GTK=OFF -DWITH_QT=OFF \
    -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_TIFF=OFF -DWITH_WEBP=OFF -DWITH_OPENJPEG=OFF -DWITH_JASPER=OFF \
    -DWITH_OPENEXR=OFF -DWITH_AVIF=OFF -DWITH_SPNG=OFF -DWITH_FREETYPE=OFF -DWITH_HARFBUZZ=OFF \
    "$@" > "$log" 2>&1 || { tail -40 "$log"; exit 1; }
}
configure_opencv build configure.log "core,imgproc,flann,$pose_module,python3,ts,imgcodecs,videoio,highgui,poly4" \
  -DOPENCV_EXTRA_MODULES_PATH="$repo/modules" -DPYTHON3_EXECUTABLE=/usr/bin/python3 \
  -DBUILD_TESTS=ON -DOPENCV_BUILD_TEST_MODULES_LIST=poly4 \
  -DBUILD_PERF_TESTS=ON -DOPENCV_BUILD_PERF_TEST_MODULES_LIST=poly4
grep -q "To be built:.*poly4" configure.log || { grep -n "poly4\|To be built" configure.log; echo "$0: poly4 is not among the modules to build" >&2; exit 1; }
t_configure=$(now)
cmake --build build -j "$(nproc)" > build.log 2>&1 || { grep -n -B2 -A12 "error" build.log | head -80; exit 1; }
t_build=$(now)

# 3. the GoogleTest suite and OpenCV's solvePnP tests on ts, and cv2.poly4 against the standalone package
build/bin/opencv_test_poly4 --gtest_filter="${POLY4_CONTRIB_TEST_FILTER:-*}"
# the benchmarks build there too; one short row shows that they run (timing is scripts/perf.sh's)
build/bin/opencv_perf_poly4 --benchmark_filter='P4PBatch/solveP4PBatch/path:auto/N:1024' \
  --benchmark_min_time=0.01 | tail -2
t_test=$(now)
loader=$work/build/python_loader
(cd / && PYTHONPATH="$loader" /usr/bin/python3 "$repo/python/ci/contrib_cv2_check.py")
t_check=$(now)

# 4. (--standalone) the standalone tree against this OpenCV without poly4, installed
if [ "$standalone" = "--standalone" ]; then
  configure_opencv plain configure-plain.log "core,imgproc,flann,$pose_module" -DBUILD_TESTS=OFF -DBUILD_PERF_TESTS=OFF \
    -DCMAKE_INSTALL_PREFIX="$work/plain-install"
  cmake --build plain -j "$(nproc)" > build-plain.log 2>&1 || { tail -40 build-plain.log; exit 1; }
  cmake --install plain > /dev/null
  config=$(dirname "$(find "$work/plain-install" -name OpenCVConfig.cmake | head -1)")
  cmake -S "$repo" -B standalone -G Ninja -DCMAKE_BUILD_TYPE=Release -DOpenCV_DIR="$config" \
    -DPOLY4_BUILD_PYTHON=OFF -DPOLY4_BUILD_SAMPLES=OFF -DPOLY4_BUILD_PERF=OFF > configure-standalone.log 2>&1 ||
    { tail -40 configure-standalone.log; exit 1; }
  cmake --build standalone -j "$(nproc)" --target opencv_poly4 opencv_poly4_test > build-standalone.log 2>&1 ||
    { grep -n -B2 -A12 "error" build-standalone.log | head -80; exit 1; }
  LD_LIBRARY_PATH="$work/plain-install/lib:${LD_LIBRARY_PATH:-}" standalone/bin/opencv_poly4_test --gtest_brief=1
  LD_LIBRARY_PATH="$work/plain-install/lib:${LD_LIBRARY_PATH:-}" ctest --test-dir standalone -R install_consumer --output-on-failure
  echo "the standalone build against OpenCV $version ($config) passes"
fi

echo "contrib build $version: sources $((t_sources - t0)) s, configure $((t_configure - t_sources)) s," \
     "build $((t_build - t_configure)) s, opencv_test_poly4 $((t_test - t_build)) s, cv2 check $((t_check - t_test)) s"
echo "$loader"
