#!/usr/bin/env bash
# The README's first command: install what is missing, build, run the demo.
#   bash scripts/demo.sh             the AprilTag samples (C++ and Python) on the bundled renders:
#                                    poses, annotated images, the table against the ground truth and
#                                    the comparison with AprilTag's and OpenCV's pose solvers
#   bash scripts/demo.sh points.txt  a pose from a file of correspondences (see samples/cpp/poly4_demo.cpp)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
# the Python package into /usr/bin/python3's site directory: import poly4 works from anywhere
cmake --install build --component python
/usr/bin/python3 -c "import poly4; print('python: poly4 installed at', poly4.__file__)"
if [ $# -gt 0 ]; then
  exec ./build/bin/poly4_demo "$@"
fi
data=samples/data/apriltag
out=build/apriltag
mkdir -p "$out"
common=("$data" --camera "$data/camera.yml" --tag-size 0.16 --ground-truth "$data/ground_truth.json")
echo "== C++: build/bin/apriltag_pose ${common[*]} --compare"
./build/bin/apriltag_pose "${common[@]}" --compare --plot "$out/compare.png" --json "$out/cpp.json" --out-dir "$out/cpp"
echo
echo "== Python: samples/python/apriltag_pose.py (the same poses; the last rows of its table)"
/usr/bin/python3 samples/python/apriltag_pose.py "${common[@]}" --json "$out/python.json" --out-dir "$out/python" | tail -3
echo
echo "annotated images: $out/cpp/ and $out/python/; JSON: $out/cpp.json, $out/python.json; plot: $out/compare.png"
