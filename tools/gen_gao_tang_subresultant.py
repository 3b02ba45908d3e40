#!/usr/bin/env python3
"""Generate modules/poly4/src/solvers/gao_tang/subresultant.generated.hpp: the quartics (5) and the
first subresultant f5 = i5 x - u5 (6) of Gao & Tang's rational P4P formula.

Development-time tool (needs sympy: `python3 -m pip install sympy`); the build uses the committed output.

  python3 tools/gen_gao_tang_subresultant.py            # rewrite the generated header
  python3 tools/gen_gao_tang_subresultant.py --check    # fail if the committed header is stale

The paper gives i5 and u5 only through a web page that is no longer available. This script derives them
and checks every step, in exact arithmetic, before it writes anything:
 1. from system (3) (w = x^2 + 1 - x q substituted into (2)) it forms f1 = h1 - h2, f3 = h3 - h4 and the
    resultants f2 = Res(f1, h1, y), f4 = Res(f3, h3, z), and checks that their coefficients are the
    a_i, b_i printed in (5) (they are, term for term);
 2. the first subresultant of the quartics f2 = sum a_i x^(4-i) and f4 = sum b_i x^(4-i) is the
    determinant polynomial of the 6 x 7 matrix of rows x^2 f2, x f2, f2, x^2 f4, x f4, f4 (columns
    x^6 .. x^0): i5 is the determinant of columns x^6..x^2 and x^1, -u5 that of columns x^6..x^2 and x^0;
 3. on exact rational data made by the paper's birational map (13) (random rational x, y, z and p..u
    give a..e), f2 and f4 vanish at x and u5 / i5 = x exactly, and (8) gives back y and z.
The output writes i5 and u5 as polynomials in a_0..a_4, b_0..b_4 (72 and 52 monomials). Evaluated in
double precision the expansions cancel badly on some data (doc/benchmarks_archive.md); the solver evaluates the
same determinant by elimination with partial pivoting and uses these only as the paper's formula, in
tests and studies.
"""
import argparse
import os
import random
import sys

import sympy as sp

from generated_output import write_or_check

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
OUTPUT = os.path.join(ROOT, "modules", "poly4", "src", "solvers", "gao_tang", "subresultant.generated.hpp")

a, b, c, d, e, p, q, r, s, t, u, x, y, z = sp.symbols("a b c d e p q r s t u x y z")
A = sp.symbols("a0:5")
B = sp.symbols("b0:5")

# (5) as printed
PAPER_A = [
    b**2 + a**2 - b * r**2 - 2 * a * b + 2 * b + 1 - 2 * a,
    -2 * a**2 * q + (4 * b * q + p * r + 2 * q) * a - p * r + p * r * b - 2 * b**2 * q - 2 * b * q + b * q * r**2,
    (2 + q**2) * a**2 + (-p * r * q - p**2 - 4 * b - 2 * q**2 * b) * a - 2 + 2 * b**2 - b * r**2 + b**2 * q**2
    + r**2 - p * r * b * q + p**2,
    -2 * a**2 * q + (p**2 * q + p * r - 2 * q + 4 * b * q) * a - p * r - 2 * b**2 * q + 2 * b * q + p * r * b,
    1 + 2 * a - 2 * b + b**2 + a**2 - 2 * a * b - p**2 * a,
]
PAPER_B = [
    d**2 + c**2 - 2 * c * d + 2 * d - d * s**2 - 2 * c + 1,
    -2 * d**2 * q + (-2 * q + q * s**2 + 4 * c * q + t * s) * d + 2 * c * q - 2 * c**2 * q - t * s + t * s * c,
    (2 + q**2) * d**2 + (-t * s * q - 2 * c * q**2 - s**2 - 4 * c) * d + 2 * c**2 + c**2 * q**2 + s**2
    - t**2 * c - 2 + t**2 - t * s * c * q,
    -2 * d**2 * q + (t * s + 2 * q + 4 * c * q) * d + t**2 * c * q - 2 * c * q - 2 * c**2 * q - t * s + t * s * c,
    1 - t**2 * c - 2 * d + 2 * c + c**2 - 2 * c * d + d**2,
]


def system3():
    w = x**2 + 1 - x * q
    h1 = x**2 + y**2 - x * y * r - a * w
    h2 = y**2 + 1 - y * p - b * w
    h3 = x**2 + z**2 - x * z * s - c * w
    h4 = z**2 + 1 - z * t - d * w
    return h1, h2, h3, h4


def check_quartics():
    h1, h2, h3, h4 = system3()
    f2 = sp.Poly(sp.resultant(sp.expand(h1 - h2), h1, y), x).all_coeffs()
    f4 = sp.Poly(sp.resultant(sp.expand(h3 - h4), h3, z), x).all_coeffs()
    for name, derived, printed in (("a", f2, PAPER_A), ("b", f4, PAPER_B)):
        for i in range(5):
            if sp.expand(derived[i] - printed[i]) != 0:
                raise SystemExit(f"(5): {name}{i} as printed is not the coefficient of the resultant")
    print("(5): the printed a_i, b_i are the coefficients of Res(f1, h1, y) and Res(f3, h3, z)")


def first_subresultant():
    M = sp.zeros(6, 7)
    for k in range(3):
        for i in range(5):
            M[k, k + i] = A[i]
            M[3 + k, k + i] = B[i]
    i5 = sp.expand(M[:, [0, 1, 2, 3, 4, 5]].det(method="berkowitz"))
    u5 = sp.expand(-M[:, [0, 1, 2, 3, 4, 6]].det(method="berkowitz"))
    return i5, u5


def check_on_exact_data(i5, u5, trials=20):
    """The birational map (13): rational x, y, z, p..u give a..e for which (2) holds exactly."""
    rng = random.Random(7)
    rat = lambda lo, hi: sp.Rational(rng.randint(lo * 97, hi * 97), 97)
    for _ in range(trials):
        X, Y, Z = rat(1, 3), rat(1, 3), rat(1, 3)
        P, Q, R, S, T, U = (rat(-1, 1) for _ in range(6))
        W = X**2 + 1 - X * Q
        vals = {a: (X**2 + Y**2 - X * Y * R) / W, b: (Y**2 + 1 - Y * P) / W, c: (X**2 + Z**2 - X * Z * S) / W,
                d: (Z**2 + 1 - Z * T) / W, p: P, q: Q, r: R, s: S, t: T}
        coef = {A[i]: PAPER_A[i].subs(vals) for i in range(5)}
        coef.update({B[i]: PAPER_B[i].subs(vals) for i in range(5)})
        f2 = sum(coef[A[i]] * X ** (4 - i) for i in range(5))
        f4 = sum(coef[B[i]] * X ** (4 - i) for i in range(5))
        I5, U5 = i5.subs(coef), u5.subs(coef)
        if f2 != 0 or f4 != 0 or I5 == 0 or U5 / I5 != X:
            raise SystemExit("exact data: u5 / i5 is not the common root of f2 and f4")
        # (7), (8): y and z from f1 = 0 and f3 = 0 at x = u5 / i5
        u7 = (1 - vals[a] + vals[b]) * U5**2 + (Q * vals[a] - vals[b] * Q) * U5 * I5 + I5**2 * (-vals[a] + vals[b] - 1)
        i7 = R * U5 * I5 - P * I5**2
        u8 = (vals[d] - vals[c] + 1) * U5**2 + (vals[c] * Q - vals[d] * Q) * U5 * I5 + (-vals[c] + vals[d] - 1) * I5**2
        i8 = S * U5 * I5 - T * I5**2
        if u7 / i7 != Y or u8 / i8 != Z:
            raise SystemExit("exact data: (8) does not give y and z back")
    print(f"exact data ({trials} rational parameter sets from (13)): u5/i5 = x, u7/i7 = y, u8/i8 = z")


def cxx(expr):
    """A sum of monomials as C++ on arrays a[5], b[5] (powers as products)."""
    terms = []
    for monom, coeff in sp.Poly(expr, *A, *B).terms():
        factors = []
        for sym, power in zip(list(A) + list(B), monom):
            name = f"{str(sym)[0]}[{str(sym)[1]}]"
            factors += [name] * power
        body = " * ".join(factors)
        k = int(coeff)
        sign = "-" if k < 0 else "+"
        mag = abs(k)
        term = body if mag == 1 else f"{mag} * {body}"
        terms.append((sign, term))
    lines = []
    for idx, (sign, term) in enumerate(terms):
        lead = ("-" if sign == "-" else "") if idx == 0 else f"{sign} "
        lines.append(f"{lead}{term}")
    return "\n        ".join(lines)


def generate(i5, u5):
    return f"""// GENERATED by tools/gen_gao_tang_subresultant.py. Do not edit.
//
// The first subresultant f5 = i5 x - u5 of the quartics f2 = a[0] x^4 + ... + a[4] and
// f4 = b[0] x^4 + ... + b[4] of Gao & Tang, equations (4)-(6): i5 and u5 expanded as polynomials in
// the coefficients ({len(i5.args)} and {len(u5.args)} monomials). The generator checks them in exact
// arithmetic (u5 / i5 is the common root of f2 and f4 on exact data). In double precision these
// expansions cancel on some data; the solver evaluates the same determinant by pivoted elimination
// (subresultant.cpp) and uses this as the paper's formula in tests and studies.
#ifndef OPENCV_POLY4_GAO_TANG_SUBRESULTANT_GENERATED_HPP
#define OPENCV_POLY4_GAO_TANG_SUBRESULTANT_GENERATED_HPP

namespace cv {{ namespace poly4 {{ namespace gao_tang {{ namespace generated {{

inline void firstSubresultantExpanded(const double a[5], const double b[5], double& i5, double& u5)
{{
    i5 = {cxx(i5)};
    u5 = {cxx(u5)};
}}

}}}}}}}}  // namespace cv::poly4::gao_tang::generated

#endif
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="exit 1 if the committed output differs")
    args = ap.parse_args()
    check_quartics()
    i5, u5 = first_subresultant()
    check_on_exact_data(i5, u5)
    text = generate(i5, u5)
    return write_or_check(OUTPUT, text, args.check, "tools/gen_gao_tang_subresultant.py")


if __name__ == "__main__":
    sys.exit(main())
