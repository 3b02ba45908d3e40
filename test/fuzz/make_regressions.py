#!/usr/bin/python3
"""Writes test/fuzz/regressions/*: the defects found by probing (issue 19) as inputs of the fuzz target,
in the byte encoding of test/fuzz/fuzz_input.hpp (each read below mirrors one read there, in order).

  defect1_refine_int_max_iterations   TermCriteria(COUNT+EPS, INT_MAX, ...): signed overflow (UBSan)
  defect2_refine_1x1x3_pose           a 1x1 three-channel rvec/tvec was never written back
  defect4_refine_huge_rvec            |rvec| >= 1.4e154 came back NaN
  defect5_float_guess_overflow        a guess with t = 1e300 came back as inf in a float output
  generic-points-on-the-camera-plane  a Generic pose with every point on the camera plane to rounding:
                                      behind it after the rvec round trip, its error not the pose's

Defects 3 and 6 (a non-rigid planar mirror seed; solvePnP and Generic disagreeing) need particular
random problems; their regression tests are in test/test_degenerate.cpp and test/test_solvepnp_inputs.cpp.
Usage: make_regressions.py [OUT_DIR]
"""
import math
import os
import struct
import sys

SPECIALS = [0.0, -0.0, 1.0, -1.0, math.nan, math.inf, -math.inf, 5e-324, 1e-308, 1e308, -1e308, 1e-12, 1e12, 0.5, 2.0,
            1e-3]
ENTRY = {"solvePnP": 0, "Generic": 1, "RefineCeres": 3, "RANSAC": 4, "batch": 6, "squareTag": 7}


class Encoder:
    def __init__(self):
        self.data = bytearray()

    def byte(self, v):
        self.data.append(v & 0xFF)

    pick = byte  # pick(n) reads one byte modulo n: write the choice itself

    def int32(self, v):
        self.data += struct.pack("<i", v)

    def number(self, x):
        for k, s in enumerate(SPECIALS):
            if (math.isnan(x) and math.isnan(s)) or (x == s and math.copysign(1, x) == math.copysign(1, s)):
                return self.byte(k)
        if float(x).is_integer() and -8 <= x <= 7:
            return self.byte(24 + int(x))
        v = x * 8192 + 32768
        if v.is_integer() and 0 <= v < 65536:
            self.byte(32)
            self.byte(int(v) & 0xFF)
            return self.byte(int(v) >> 8)
        self.byte(250)
        self.data += struct.pack("<d", x)

    def unit(self, x):
        v = int(round(x * 8192 + 32768))
        self.byte(v & 0xFF)
        self.byte(v >> 8)

    def vec3(self, v):
        for x in v:
            self.number(x)


def scene(enc, count=10):
    """problem(): a noisy non-planar scene of `count` (3..14) points in N x 3 / N x 2 CV_64F, f = 600, no
    distortion; the reads of problem(), sceneValues(), pointArray() twice, cameraMatrix(), distortion()"""
    enc.pick(1)                 # count: not a multiple-of-4 batch
    enc.pick(count - 3)         # 3 + pick(12)
    enc.pick(1)                 # f: not a raw number
    enc.pick(4)                 # f = 200 + 100 * 4
    enc.pick(6)                 # kind 6: a plain scene
    for i in range(count):      # object points in [-1, 1]^3
        for x in [((i * 37) % 17 - 8) / 8.0, ((i * 53) % 13 - 6) / 6.0 * 0.75, ((i * 29) % 11 - 5) / 5.0 * 0.5]:
            enc.unit(x)
    for x in [0.25, -0.125, 0.5]:  # rvec
        enc.unit(x)
    enc.unit(0.5)               # tx / 0.1
    enc.unit(-0.25)             # ty / 0.1
    enc.pick(2)                 # tz = 3 + 2
    enc.pick(1)                 # noise 0.5 px
    for i in range(2 * count):
        enc.byte((i * 97) % 256)
    arrays_and_camera(enc)


def raw_scene(enc, obj, img):
    """problem() with raw numbers: the object and image points given, f = 200, arrays and camera as in scene()"""
    enc.pick(1)                 # count: not a multiple-of-4 batch
    enc.pick(len(obj) - 3)      # 3 + pick(12)
    enc.pick(1)                 # f: not a raw number
    enc.pick(0)                 # f = 200
    enc.pick(0)                 # kind 0: raw numbers
    for x in [v for P in obj for v in P] + [v for q in img for v in q]:
        enc.number(x)
    arrays_and_camera(enc)


def arrays_and_camera(enc):
    """the rest of problem(): N x 3 / N x 2 CV_64F arrays, the camera matrix as it is, no distortion"""
    for which in range(2):      # object, then image points: N x dims (layout table entry 0), CV_64F
        if which == 1:
            enc.pick(1)         # the image array has every point
        enc.pick(0)
        enc.pick(0)
    enc.pick(5)                 # camera matrix as it is
    enc.pick(1)                 # distortion: not an odd length ...
    enc.pick(1)                 # ... none
    enc.pick(1)                 # not transposed


def refine(enc, r0, t0, max_count, eps, loss, layout):
    enc.pick(ENTRY["RefineCeres"])
    scene(enc)
    enc.vec3(r0)
    enc.vec3([t0[0], t0[1], t0[2] - 3])
    enc.pick(3)                 # type COUNT + EPS
    enc.pick(0)                 # maxCount from int32
    enc.int32(max_count)
    enc.pick(1)                 # eps given
    enc.number(eps)
    enc.pick(loss)              # 0 trivial, 1 Huber, 2 Cauchy
    enc.pick(1)                 # no invalid loss
    enc.pick(1)                 # scale 1
    enc.pick(layout)            # 0: 3x1, 1: 1x3, 2: 1x1 three-channel


GENERIC_ON_THE_CAMERA_PLANE = (
    [[3.5491018180749444e-11, 8.0960190806869067e-11, 0], [-4.1816491990049025e-11, 3.4616820265706231e-11, 0],
     [6.8031665039323166e-11, 2.5050339828228775e-11, 0], [6.3464337835407747e-11, 7.4018920934205819e-11, 0],
     [7.5132067484200745e-11, -2.6405817840839007e-11, 0]],
    [[-4.1780280554496439e+29, 2.6691841300048025e+29], [2.08423875373124e+29, -6.1176432825953511e+29],
     [5.422112258746876e+29, -7.7633335442611481e+29], [1.0891012581755377e+29, -4.6333745069014374e+29],
     [-3.7695812497602331e+29, -8.3122445226536781e+28]])


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "regressions")
    os.makedirs(out, exist_ok=True)
    cases = {}
    e = Encoder()
    refine(e, [0.25, -0.125, 0.5], [0.05, -0.025, 5.0], 2**31 - 1, 1e-12, 0, 0)
    cases["defect1_refine_int_max_iterations"] = e
    e = Encoder()
    refine(e, [0.2, -0.1, 0.45], [0.04, -0.02, 5.1], 20, 1e-9, 0, 2)
    cases["defect2_refine_1x1x3_pose"] = e
    e = Encoder()
    refine(e, [1.5e154, 0.0, 0.0], [0.05, -0.025, 5.0], 20, 1e-9, 0, 0)
    cases["defect4_refine_huge_rvec"] = e
    e = Encoder()
    e.pick(ENTRY["solvePnP"])
    scene(e)
    e.pick(0)                   # flag: POLY4 (the first three entries of the list)
    e.pick(0)                   # useExtrinsicGuess: pick(4) == 0
    e.pick(3)                   # layout 3: 3x1 CV_32F
    e.vec3([0.25, -0.125, 0.5])
    e.vec3([0.0, 0.0, 1e300])   # tvec guess (+1 on z)
    cases["defect5_float_guess_overflow"] = e
    # five coplanar points 1e-10 across seen at 1e29 px: the pose found had tz ~ 1e-34, and after the
    # rvec round trip a point behind the camera, and a reported error 16% below the returned pose's
    e = Encoder()
    e.pick(ENTRY["Generic"])
    raw_scene(e, GENERIC_ON_THE_CAMERA_PLANE[0], GENERIC_ON_THE_CAMERA_PLANE[1])
    e.pick(0)                   # flag: POLY4
    e.pick(1)                   # the float-output call too
    cases["generic-points-on-the-camera-plane"] = e
    for name, enc in cases.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(bytes(enc.data))
        print("%s: %d bytes" % (name, len(enc.data)))


if __name__ == "__main__":
    main()
