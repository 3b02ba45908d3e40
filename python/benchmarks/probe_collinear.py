#!/usr/bin/python3
"""Probe of issue 19's nearly collinear family: 4 noise-free points on a line with offsets of 1e-4 to
1e-3 of its length; counts the POLY4 solvePnP calls above 1e-6 px RMS, and what a further
solvePnPRefineCeres reaches from them. Usage: PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/probe_collinear.py"""
import cv2
import numpy as np
import poly4
rng = np.random.default_rng(1)
K = np.array([[800., 0, 320], [0, 800, 240], [0, 0, 1]])
bad = 0; total = 0; worst = []
for trial in range(400):
    off = 10 ** rng.uniform(-4, -3)
    d = rng.normal(size=3); d /= np.linalg.norm(d)
    s = rng.uniform(-1, 1, 4)
    perp = np.cross(d, rng.normal(size=3)); perp /= np.linalg.norm(perp)
    obj = np.outer(s, d) + off * np.outer(rng.normal(size=4), perp) + off * np.outer(rng.normal(size=4), np.cross(d, perp))
    rvec = rng.normal(size=3); tvec = np.array([0, 0, 6.0]) + rng.normal(size=3) * 0.3
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, None); img = img.reshape(-1, 2)
    try:
        ok, r, t = poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4)
    except cv2.error as e:
        continue
    if not ok: continue
    total += 1
    p, _ = cv2.projectPoints(obj, r, t, K, None)
    rms = np.sqrt(np.mean(np.sum((p.reshape(-1, 2) - img) ** 2, 1)))
    r2, t2 = poly4.solvePnPRefineCeres(obj, img, K, None, r.copy(), t.copy(), (3, 200, 1e-15))
    p2, _ = cv2.projectPoints(obj, r2, t2, K, None)
    rms2 = np.sqrt(np.mean(np.sum((p2.reshape(-1, 2) - img) ** 2, 1)))
    if rms > 1e-6:
        bad += 1; worst.append((rms, rms2))
print("calls", total, "rms > 1e-6:", bad)
print(sorted(worst)[-8:])
