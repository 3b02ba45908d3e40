#!/usr/bin/env python3
"""Generate modules/poly4/src/solvers/lehavi_osserman/quadric_coeffs.generated.hpp from Appendix A of Lehavi & Osserman.

Development-time tool (needs sympy: `python3 -m pip install sympy`); the build uses the committed output.

  python3 tools/gen_quadric_coeffs.py            # rewrite the generated header
  python3 tools/gen_quadric_coeffs.py --check    # fail if the committed header is stale

What it does:
 1. parses tools/lehavi_osserman_appendix_a.txt as printed (`c0^2a0b1d0d1` = c0^2*a0*b1*d0*d1; the stray
    quote at the end of x32 is dropped);
 2. checks the paper's claims exactly, in rationals, on Example 3.8: Q0(1) = 0, Q3(9) = 0, and that the
    transpositions tau01 / tau02 of Definition 3.5 turn Q0 into quadrics Q1, Q2 with Q1(25/9) = 0,
    Q2(16/9) = 0; it refuses to write anything if one fails;
 3. writes the twelve coefficients of Q_0..Q_3 as one expression DAG: multivariate Horner schemes
    (`fma(v, P1, P0)` = v*P1 + P0) whose sub-polynomials keep their integer content as a factor, with
    identical sub-polynomials computed once and the products by -2 folded into their fma as additions
    (twice(x) = x + x, exact), and checks that the DAG expands exactly to the appendix.

The output is a template over the scalar type: the kernel is written in calls (fma, mul, add, neg,
constant) so the same generated text serves the scalar path (double) and the universal-intrinsics batch
path (v_float64) through overloads.
"""
import argparse
import math
import os
import re
import sys
from fractions import Fraction

import sympy as sp

from generated_output import write_or_check

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
APPENDIX = os.path.join(HERE, "lehavi_osserman_appendix_a.txt")
OUTPUT = os.path.join(ROOT, "modules", "poly4", "src", "solvers", "lehavi_osserman", "quadric_coeffs.generated.hpp")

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


# Letters in the order Horner factors them out (within a letter, the most frequent index first).
# Over all 24 orders, c, a, d, b gives the fewest operations: 724 before the twelve final scalings
# (a, b, c, d: 878; the worst, b, a, c, d: 981). The per-coefficient greedy Horner form this replaced
# took 1576.
LETTER_ORDER = "cadb"
TARGETS = [("x0", None), ("x0", (0, 1)), ("x0", (0, 2)), ("x3", None)]  # Q_0, Q_1 = tau01 Q_0, Q_2 = tau02 Q_0, Q_3


class Dag:
    """The twelve coefficients as one expression DAG: a multivariate Horner scheme per coefficient in
    which every sub-polynomial carries its integer content (a scale) instead of multiplying its terms
    by constants, and identical sub-polynomials (within and across the four quadrics) are one node."""

    def __init__(self):
        self.memo = {}  # polynomial (frozen terms) -> (scale, key)

    @staticmethod
    def node(*key):
        """A node is its key, (op, operand...) with operands node keys, names or numbers: equal
        sub-expressions are equal keys, so each is computed once (reachable_ops, render)."""
        return key

    @staticmethod
    def scaled(key, s):
        """key * s as a node (s an integer; key None stands for 1)."""
        if key is None:
            return ("const", s)
        if s == 1:
            return key
        if s == -1:
            return ("neg", key)
        return Dag.times(key, s)

    @staticmethod
    def times(key, k):
        """key * k for an integer k: by 2 and 4 as additions (twice), which are exact and leave the
        multipliers, which bound the coefficients on AVX2, to the rest."""
        if k == 2:
            return ("twice", key)
        if k == 4:
            return ("twice", ("twice", key))
        return ("mul", key, ("const", k))

    def emit(self, terms):
        """(s, key) with polynomial = s * value(key); key None stands for 1."""
        frozen = frozenset(terms.items())
        if frozen not in self.memo:
            self.memo[frozen] = self._emit(terms)
        return self.memo[frozen]

    def _emit(self, terms):
        content = 0
        for c in terms.values():
            content = math.gcd(content, abs(c))
        if terms[max(terms)] < 0:
            content = -content
        terms = {e: c // content for e, c in terms.items()}
        counts = [sum(1 for e in terms if e[v] > 0) for v in range(len(NAMES))]
        if max(counts) == 0:
            return content, None
        rank = {l: i for i, l in enumerate(reversed(LETTER_ORDER))}
        best = max(range(len(NAMES)), key=lambda v: (counts[v] > 0, rank[NAMES[v][0]], counts[v], -v))
        with_v, without_v = {}, {}
        for e, c in terms.items():
            if e[best] > 0:
                e2 = list(e)
                e2[best] -= 1
                with_v[tuple(e2)] = c
            else:
                without_v[e] = c
        var = self.node("var", NAMES[best])
        s1, n1 = self.emit(with_v)
        # the polynomial / content = s1 var n1 + s0 n0
        if not without_v:
            return content * s1, var if n1 is None else self.node("mul", var, n1)
        s0, n0 = self.emit(without_v)
        if n0 is None:  # s1 (var n1 + s0 / s1), the constant exact when the ratio is a power of two
            r = Fraction(s0, s1)
            if r.denominator & (r.denominator - 1) == 0:
                k = self.node("const", float(r))
                return content * s1, self.node("add", var, k) if n1 is None else self.node("fma", var, n1, k)
            return content, self.node("fma", var, self.scaled(n1, s1), self.node("const", s0))
        if n1 is not None and s0 == s1:
            return content * s1, self.node("fma", var, n1, n0)
        if n1 is not None and s0 == -s1:
            return content * s1, self.node("fms", var, n1, n0)
        if n1 is None and abs(s0) == abs(s1):
            return content * s1, self.node("add" if s0 == s1 else "sub", var, n0)
        if s0 % s1 == 0:  # s1 (var n1 + k n0)
            k = self.node("const", s0 // s1)
            if n1 is None:
                return content * s1, self.node("fma", n0, k, var)
            return content * s1, self.node("fma", var, n1, self.times(n0, s0 // s1))
        if s1 % s0 == 0:  # s0 (var (k n1) + n0)
            k = self.node("const", s1 // s0)
            return content * s0, self.node("fma", var, k if n1 is None else self.times(n1, s1 // s0), n0)
        return content, self.node("fma", var, self.scaled(n1, s1), self.scaled(n0, s0))


def target_polys(polys):
    out = []
    for prefix, perm in TARGETS:
        cs = [polys[f"{prefix}{k}"] for k in range(3)]
        out.append([transpose(c, *perm) if perm else c for c in cs])
    return out


def poly_terms(expr):
    p = sp.Poly(expr, *[SYMS[n] for n in NAMES])
    return {e: int(c) for e, c in p.terms()}


def is_minus_two_times(key):
    return isinstance(key, tuple) and key[0] == "mul" and key[2] == ("const", -2)


def fold_minus_two(roots):
    """The roots with every product by -2 folded into the fma consuming it, as twice(x) = x + x:
    fma(a, b, -2x) = fms(a, b, twice(x)), fma(a, -2x, c) = fnma(a, twice(x), c) = c - a twice(x).
    Exact (2x is), and the multiplication becomes an addition: on AVX2 the adders have a port the
    multipliers do not, and the multipliers are what the coefficients are bound by."""
    memo = {}

    def rw(key):
        if not isinstance(key, tuple) or key[0] in ("var", "const"):
            return key
        if key not in memo:
            op, args = key[0], key[1:]
            if op == "fma" and is_minus_two_times(args[2]):
                memo[key] = ("fms", rw(args[0]), rw(args[1]), ("twice", rw(args[2][1])))
            elif op == "fma" and is_minus_two_times(args[1]):
                memo[key] = ("fnma", rw(args[0]), ("twice", rw(args[1][1])), rw(args[2]))
            elif op == "fma" and is_minus_two_times(args[0]):
                memo[key] = ("fnma", rw(args[1]), ("twice", rw(args[0][1])), rw(args[2]))
            else:
                memo[key] = (op,) + tuple(rw(a) for a in args)
        return memo[key]

    return [[(s, rw(key)) for s, key in q] for q in roots]


def reachable_ops(roots, scaled=True):
    """The operation nodes the twelve coefficients need, each once (without their final scales when
    scaled is False)."""
    seen, stack = set(), [Dag.scaled(k, s) if scaled else k for q in roots for s, k in q]
    while stack:
        key = stack.pop()
        if not isinstance(key, tuple) or key[0] in ("var", "const") or key in seen:
            continue
        seen.add(key)
        stack.extend(key[1:])
    return seen


def build(polys):
    """The DAG's twelve roots (scale, key), with the products by -2 folded, checked to expand exactly
    to the appendix polynomials."""
    dag = Dag()
    roots = fold_minus_two([[dag.emit(poly_terms(c)) for c in q] for q in target_polys(polys)])
    value = {}

    def evaluate(key):
        if key not in value:
            op, args = key[0], key[1:]
            if op == "var":
                value[key] = SYMS[args[0]]
            elif op == "const":
                value[key] = sp.nsimplify(args[0])
            else:
                v = [evaluate(a) for a in args]
                value[key] = {"mul": lambda: v[0] * v[1], "add": lambda: v[0] + v[1], "sub": lambda: v[0] - v[1],
                              "neg": lambda: -v[0], "twice": lambda: 2 * v[0], "fma": lambda: v[0] * v[1] + v[2],
                              "fms": lambda: v[0] * v[1] - v[2], "fnma": lambda: v[2] - v[0] * v[1]}[op]()
        return value[key]

    for q, targets in zip(roots, target_polys(polys)):
        for (s, key), target in zip(q, targets):
            got = s * (1 if key is None else evaluate(key))
            if sp.expand(got - target) != 0:
                raise SystemExit("the generated DAG does not expand to the appendix polynomial")
    return roots


def quadric_signs(roots):
    """sigma_i with the scales of Q_i's coefficients (sigma_i, 2 sigma_i, 4 sigma_i), sigma_i = +-1: then
    Q_i(x) = sigma_i (U_i2 (2x)^2 + U_i1 (2x) + U_i0) for the unscaled U, the form the batch kernel
    solves (its roots are halved, exactly). Refuses any other pattern."""
    signs = []
    for q in roots:
        scales = [s for s, _ in q]
        if abs(scales[0]) != 1 or scales[1] != 2 * scales[0] or scales[2] != 4 * scales[0]:
            raise SystemExit(f"unexpected coefficient scales {scales}")
        signs.append(scales[0])
    return signs


def render(roots):
    """C++ statements: a node used more than once becomes a named temporary, the others are inlined.
    The function writes the unscaled coefficients U[i][k]."""
    uses = {}
    for key in reachable_ops(roots, scaled=False):
        for a in key[1:]:
            if isinstance(a, tuple) and a[0] not in ("var", "const"):
                uses[a] = uses.get(a, 0) + 1
    names, lines = {}, []

    def expr(key):
        op, args = key[0], key[1:]
        if op == "var":
            return args[0]
        if op == "const":
            return f"constant<T>({float(args[0])!r})"
        if key in names:
            return names[key]
        text = f"{op}({', '.join(expr(a) for a in args)})"
        if uses.get(key, 0) > 1:
            names[key] = f"t{len(names)}"
            lines.append(f"    const T {names[key]} = {text};")
            return names[key]
        return text

    for q, quadric in enumerate(roots):
        for k, (s, key) in enumerate(quadric):
            lines.append(f"    U[{q}][{k}] = {expr(key)};")
    return lines


def generate(polys):
    roots = build(polys)
    body = render(roots)
    signs = quadric_signs(roots)
    cost = len(reachable_ops(roots, scaled=False))
    out = []
    out.append("// GENERATED by tools/gen_quadric_coeffs.py from tools/lehavi_osserman_appendix_a.txt. Do not edit.")
    out.append("//")
    out.append("// Coefficients X_ij of the quadrics Q_0..Q_3 of Lehavi & Osserman, Appendix A, as one expression")
    out.append("// DAG: a multivariate Horner scheme (fma(v, p, q) = v*p + q, fms(v, p, q) = v*p - q) in which each")
    out.append("// sub-polynomial keeps its integer content as a factor instead of multiplying its terms by")
    out.append("// constants, and sub-polynomials shared among the coefficients and among the four quadrics are")
    out.append("// computed once (Q_1 and Q_2 are Q_0 under the index transpositions tau01, tau02, Definition 3.5).")
    out.append(f"// {cost} arithmetic operations for all twelve coefficients, without their final scales by 1, 2,")
    out.append("// 4 (quadricCoefficientsUnscaled); the products by -2 are folded into their fma as twice(x) = x + x")
    out.append("// (fms(a, b, twice(x)), fnma(a, twice(x), c) = c - a b), and those by 2 and 4 are twice(x): exact,")
    out.append("// and additions in place of multiplications.")
    out.append("// The generator checked Example 3.8 and that the DAG expands exactly to the appendix polynomials.")
    out.append("// T needs fma, fms, fnma(T,T,T); mul, add, sub(T,T); neg, twice(T); constant<T>(double): found by")
    out.append("// overload resolution.")
    out.append("#ifndef OPENCV_POLY4_QUADRIC_COEFFS_GENERATED_HPP")
    out.append("#define OPENCV_POLY4_QUADRIC_COEFFS_GENERATED_HPP")
    out.append("")
    out.append("namespace cv { namespace poly4 { namespace detail {")
    out.append("")
    out.append("// Q_i(x) = X[i][2] x^2 + X[i][1] x + X[i][0], x = z_i^2 (Lemma 3.3), with X[i][k] = kQuadricSign[i] 2^k U[i][k]:")
    out.append("// Q_i(x) = kQuadricSign[i] (U[i][2] y^2 + U[i][1] y + U[i][0]) for y = 2x. The signs and the powers")
    out.append("// of two change no root (beyond halving it, exactly), so the batch kernel solves the U directly.")
    out.append("constexpr double kQuadricSign[4] = {" + ", ".join(f"{float(s)!r}" for s in signs) + "};")
    out.append("")
    out.append("template <typename T>")
    out.append("inline void quadricCoefficientsUnscaled(const T a[3], const T b[3], const T c[3], const T d[3], T U[4][3])")
    out.append("{")
    out.append("    " + " ".join(f"const T& {l}{i} = {l}[{i}];" for l in "ab" for i in range(3)))
    out.append("    " + " ".join(f"const T& {l}{i} = {l}[{i}];" for l in "cd" for i in range(3)))
    out.extend(body)
    out.append("}")
    out.append("")
    out.append("template <typename T>")
    out.append("inline void quadricCoefficients(const T a[3], const T b[3], const T c[3], const T d[3], T X[4][3])")
    out.append("{")
    out.append("    quadricCoefficientsUnscaled(a, b, c, d, X);")
    out.append("    for (int i = 0; i < 4; i++)")
    out.append("        for (int k = 0; k < 3; k++)")
    out.append("            X[i][k] = mul(X[i][k], constant<T>(kQuadricSign[i] * (1 << k)));")
    out.append("}")
    out.append("")
    out.append("}}}  // namespace cv::poly4::detail")
    out.append("")
    out.append("#endif")
    return "\n".join(out) + "\n", cost


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="exit 1 if the committed output differs")
    args = ap.parse_args()
    polys = parse_appendix(APPENDIX)
    for name, _, root in check_example_38(polys):
        print(f"Example 3.8: {name} vanishes at {root}")
    text, cost = generate(polys)
    print(f"{cost} arithmetic operations for the twelve coefficients")
    return write_or_check(OUTPUT, text, args.check, "tools/gen_quadric_coeffs.py")


if __name__ == "__main__":
    sys.exit(main())
