#!/usr/bin/env python3
"""Generate modules/poly4/src/quadric_coeffs.generated.hpp from Appendix A of Lehavi & Osserman.

Development-time tool (needs sympy: `python3 -m pip install sympy`); the build uses the committed output.

  python3 tools/gen_quadric_coeffs.py            # rewrite the generated header
  python3 tools/gen_quadric_coeffs.py --check    # fail if the committed header is stale

What it does:
 1. parses tools/lehavi_osserman_appendix_a.txt as printed (`c0^2a0b1d0d1` = c0^2*a0*b1*d0*d1; the stray
    quote at the end of x32 is dropped);
 2. checks the paper's claims exactly, in rationals, on Example 3.8: Q0(1) = 0, Q3(9) = 0, and that the
    transpositions tau01 / tau02 of Definition 3.5 turn Q0 into quadrics Q1, Q2 with Q1(25/9) = 0,
    Q2(16/9) = 0; it refuses to write anything if one fails;
 3. writes each coefficient polynomial in greedy multivariate Horner form, i.e. a tree of fused
    multiply-adds `fma(v, P1, P0)` = v*P1 + P0, where v is the variable occurring in most monomials.

The output is a template over the scalar type: the kernel is written in calls (fma, mul, add, neg,
constant) so the same generated text serves the scalar path (double) and the universal-intrinsics batch
path (v_float64) through overloads.
"""
import argparse
import os
import re
import sys
from fractions import Fraction

import sympy as sp

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
APPENDIX = os.path.join(HERE, "lehavi_osserman_appendix_a.txt")
OUTPUT = os.path.join(ROOT, "modules", "poly4", "src", "quadric_coeffs.generated.hpp")

NAMES = [f"{l}{i}" for l in "abcd" for i in range(3)]
SYMS = {n: sp.Symbol(n) for n in NAMES}


def parse_appendix(path):
    text = open(path).read()
    text = "\n".join(l for l in text.splitlines() if not l.startswith("#"))
    polys = {}
    for m in re.finditer(r"(x\d\d)\s*=\s*([^=]*?)(?=\n\s*x\d\d\s*=|\Z)", text, re.S):
        name, body = m.group(1), m.group(2)
        body = re.sub(r"\s+", "", body).rstrip('"')  # the stray quote of x32
        terms = re.findall(r"([+-]?)(\d*)((?:[abcd][0-2](?:\^\d+)?)+)", body)
        # every character must be consumed by the term pattern: guards against a silent misparse
        rebuilt = "".join(s + c + v for s, c, v in terms)
        if rebuilt != body:
            raise SystemExit(f"{name}: could not parse the appendix text")
        poly = sp.Integer(0)
        for sign, coef, mono in terms:
            c = int(coef) if coef else 1
            if sign == "-":
                c = -c
            term = sp.Integer(c)
            for var, exp in re.findall(r"([abcd][0-2])(?:\^(\d+))?", mono):
                term *= SYMS[var] ** (int(exp) if exp else 1)
            poly += term
        polys[name] = sp.expand(poly)
    expected = ["x00", "x01", "x02", "x30", "x31", "x32"]
    if sorted(polys) != expected:
        raise SystemExit(f"expected {expected}, found {sorted(polys)}")
    return polys


def transpose(expr, i, j):
    """Apply the index transposition tau_ij of Definition 3.5 to a, b, c, d (z3 is fixed)."""
    sub = {}
    for l in "abcd":
        sub[SYMS[f"{l}{i}"]] = SYMS[f"{l}{j}"]
        sub[SYMS[f"{l}{j}"]] = SYMS[f"{l}{i}"]
    return expr.xreplace(sub)


def check_example_38(polys):
    """Example 3.8: depths 1, 5/3, 4/3, 3, so the z_i^2 are 1, 25/9, 16/9, 9."""
    F = sp.Rational
    vals = {"a0": 1, "a1": 2, "a2": 1, "c0": 9, "c1": 10, "c2": 11,
            "b0": 6, "b1": F(99, 25), "b2": F(45, 8), "d0": F(9, 2), "d1": F(21, 4), "d2": F(24, 5)}
    vals = {SYMS[k]: sp.nsimplify(v) for k, v in vals.items()}
    x = sp.Symbol("x")

    def q(prefix, perm=None):
        cs = [polys[f"{prefix}{k}"] for k in range(3)]
        if perm:
            cs = [transpose(c, *perm) for c in cs]
        return sum(c.xreplace(vals) * x ** k for k, c in enumerate(cs))

    checks = [("Q0", q("x0"), 1), ("Q1 = tau01 Q0", q("x0", (0, 1)), F(25, 9)),
              ("Q2 = tau02 Q0", q("x0", (0, 2)), F(16, 9)), ("Q3", q("x3"), 9)]
    for name, poly, root in checks:
        val = sp.simplify(poly.subs(x, root))
        lead = sp.simplify(poly.coeff(x, 2))
        if val != 0 or lead == 0:
            raise SystemExit(f"Example 3.8 check failed: {name}({root}) = {val}, leading coefficient {lead}")
    return checks


class Horner:
    """Greedy multivariate Horner: P = v * P1 + P0 with v the most frequent variable."""

    def __init__(self):
        self.nodes = 0  # fma / mul / add / sub / neg nodes emitted

    def emit(self, terms):
        # terms: dict {exponent tuple: integer coefficient}
        terms = {e: c for e, c in terms.items() if c != 0}
        if not terms:
            return "constant<T>(0.0)"
        counts = [sum(1 for e in terms if e[v] > 0) for v in range(len(NAMES))]
        best = max(range(len(NAMES)), key=lambda v: (counts[v], -v))
        if counts[best] == 0:  # only the constant term is left
            (c,) = terms.values()
            return f"constant<T>({float(c)!r})"
        with_v, without_v = {}, {}
        for e, c in terms.items():
            if e[best] > 0:
                e2 = list(e)
                e2[best] -= 1
                with_v[tuple(e2)] = c
            else:
                without_v[e] = c
        var = NAMES[best]
        rest = self.emit(without_v) if without_v else None
        self.nodes += 1
        unit = list(with_v.values())[0] if list(with_v) == [(0,) * len(NAMES)] else None
        if unit == 1:  # v * 1 (+ P0)
            if rest is None:
                self.nodes -= 1
                return var
            return f"add({var}, {rest})"
        if unit == -1:  # v * -1 (+ P0)
            return f"neg({var})" if rest is None else f"sub({rest}, {var})"
        inner = self.emit(with_v)
        if rest is None:
            return f"mul({var}, {inner})"
        return f"fma({var}, {inner}, {rest})"


def poly_terms(expr):
    p = sp.Poly(expr, *[SYMS[n] for n in NAMES])
    return {e: int(c) for e, c in p.terms()}


def generate(polys):
    groups = [("quadricQ0Coefficients", "x0", "Q_0(x) = X[2] x^2 + X[1] x + X[0], x = z_0^2 (Definition 3.4)"),
              ("quadricQ3Coefficients", "x3", "Q_3(x) = X[2] x^2 + X[1] x + X[0], x = z_3^2")]
    out = []
    out.append("// GENERATED by tools/gen_quadric_coeffs.py from tools/lehavi_osserman_appendix_a.txt. Do not edit.")
    out.append("//")
    out.append("// Coefficients X_ij of the quadrics Q_0 and Q_3 of Lehavi & Osserman, Appendix A, in greedy Horner")
    out.append("// form (fma(v, p, q) = v*p + q). Q_1 and Q_2 are Q_0 under the index transpositions tau01, tau02")
    out.append("// (Definition 3.5): call quadricQ0Coefficients with the indices of a, b, c, d permuted.")
    out.append("// The generator checked Example 3.8 exactly before writing this file.")
    out.append("// T needs fma(T,T,T); mul, add, sub(T,T); neg(T); constant<T>(double): found by overload resolution.")
    out.append("#ifndef OPENCV_POLY4_QUADRIC_COEFFS_GENERATED_HPP")
    out.append("#define OPENCV_POLY4_QUADRIC_COEFFS_GENERATED_HPP")
    out.append("")
    out.append("namespace cv { namespace poly4 { namespace detail {")
    counts = {}
    for fname, prefix, doc in groups:
        out.append("")
        out.append(f"// {doc}")
        out.append("template <typename T>")
        out.append(f"inline void {fname}(const T& a0, const T& a1, const T& a2, const T& b0, const T& b1, const T& b2,")
        out.append(f"{' ' * (len(fname) + 12)}const T& c0, const T& c1, const T& c2, const T& d0, const T& d1, const T& d2,")
        out.append(f"{' ' * (len(fname) + 12)}T X[3])")
        out.append("{")
        used = set().union(*(polys[f"{prefix}{k}"].free_symbols for k in range(3)))
        unused = [n for n in NAMES if SYMS[n] not in used]
        if unused:
            out.append("    " + " ".join(f"(void){n};" for n in unused) + "  // kept for one signature")
        for k in range(3):
            h = Horner()
            code = h.emit(poly_terms(polys[f"{prefix}{k}"]))
            counts[f"{prefix}{k}"] = h.nodes
            out.append(f"    // x{prefix[1]}{k}: {len(polys[f'{prefix}{k}'].args)} monomials, {h.nodes} arithmetic nodes")
            out.append(f"    X[{k}] = {code};")
        out.append("}")
    out.append("")
    out.append("}}}  // namespace cv::poly4::detail")
    out.append("")
    out.append("#endif")
    return "\n".join(out) + "\n", counts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="exit 1 if the committed output differs")
    args = ap.parse_args()
    polys = parse_appendix(APPENDIX)
    for name, _, root in check_example_38(polys):
        print(f"Example 3.8: {name} vanishes at {root}")
    text, counts = generate(polys)
    print("Horner nodes:", ", ".join(f"{k} {v}" for k, v in counts.items()))
    if args.check:
        current = open(OUTPUT).read() if os.path.exists(OUTPUT) else ""
        if current != text:
            print(f"{OUTPUT} is stale: rerun tools/gen_quadric_coeffs.py", file=sys.stderr)
            return 1
        print("generated header is up to date")
        return 0
    with open(OUTPUT, "w") as f:
        f.write(text)
    print(f"wrote {OUTPUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
