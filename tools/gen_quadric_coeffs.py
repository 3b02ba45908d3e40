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
 3. writes the twelve coefficients of Q_0..Q_3 as one expression DAG. Grouped by their monomials in
    b and d, the coefficients' polynomials in a and c factor, mostly into linear forms such as
    a2 + c0 - c1 that recur across the twelve. Those linear forms become variables of their own (L0,
    L1, ..., each one addition from the variables or the forms before it), and the coefficients, as
    polynomials in a, b, c, d and the L, are written as multivariate Horner schemes (`fma(v, P1, P0)` =
    v*P1 + P0) whose sub-polynomials keep their integer content as a factor, with identical
    sub-polynomials computed once and the products by -2 folded into their fma as additions (twice(x) =
    x + x, exact); it checks that the DAG expands exactly to the appendix.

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


# Variable groups in the order Horner factors them out (b first, d last; within a group, the most
# frequent variable first); L are the linear forms in a and c. Over all 120 orders, b, c, a, L, d gives
# the fewest operations. Without the linear forms the best order (c, a, d, b) took 720 operations, and
# the per-coefficient greedy Horner form before it 1576.
GROUP_ORDER = "bcaLd"
TARGETS = [("x0", None), ("x0", (0, 1)), ("x0", (0, 2)), ("x3", None)]  # Q_0, Q_1 = tau01 Q_0, Q_2 = tau02 Q_0, Q_3


class Dag:
    """The twelve coefficients as one expression DAG: a multivariate Horner scheme per coefficient in
    which every sub-polynomial carries its integer content (a scale) instead of multiplying its terms
    by constants, and identical sub-polynomials (within and across the four quadrics) are one node.
    names lists the variables of the exponent tuples."""

    def __init__(self, names):
        self.names = names
        self.memo = {}  # polynomial (frozen terms) -> (scale, key)
        rank = {g: i for i, g in enumerate(reversed(GROUP_ORDER))}
        self.rank = [rank[n[0] if n[0] in "abcd" else "L"] for n in names]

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
        counts = [sum(1 for e in terms if e[v] > 0) for v in range(len(self.names))]
        if max(counts) == 0:
            return content, None
        best = max(range(len(self.names)), key=lambda v: (counts[v] > 0, self.rank[v], counts[v], -v))
        with_v, without_v = {}, {}
        for e, c in terms.items():
            if e[best] > 0:
                e2 = list(e)
                e2[best] -= 1
                with_v[tuple(e2)] = c
            else:
                without_v[e] = c
        var = self.node("var", self.names[best])
        s1, n1 = self.emit(with_v)
        # the polynomial / content = s1 var n1 + s0 n0
        if not without_v:
            return content * s1, var if n1 is None else self.node("mul", var, n1)
        s0, n0 = self.emit(without_v)
        if n0 is None:
            return self._plus_constant(content, var, s1, n1, s0)
        return self._plus_node(content, var, s1, n1, s0, n0)

    def _plus_constant(self, content, var, s1, n1, s0):
        """content (s1 var n1 + s0): s1 (var n1 + s0 / s1), the constant exact when the ratio is a power of two"""
        r = Fraction(s0, s1)
        if r.denominator & (r.denominator - 1) == 0:
            k = self.node("const", float(r))
            return content * s1, self.node("add", var, k) if n1 is None else self.node("fma", var, n1, k)
        return content, self.node("fma", var, self.scaled(n1, s1), self.node("const", s0))

    def _plus_node(self, content, var, s1, n1, s0, n0):
        """content (s1 var n1 + s0 n0), with the common factor of s0 and s1 taken out where there is one"""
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


AC = [SYMS[f"{l}{i}"] for l in "ac" for i in range(3)]
BD = [SYMS[f"{l}{i}"] for l in "bd" for i in range(3)]


def poly_terms(expr, syms):
    return {e: int(c) for e, c in sp.Poly(expr, *syms).terms()}


def factored_terms(coef):
    """The coefficient as [(content, monomial in b and d, [(factor, exponent)])]: grouped by its
    monomials in b and d, each polynomial in a and c factored over the integers."""
    out = []
    for mon, ac_poly in sp.Poly(coef, *BD).terms():
        content, factors = sp.factor_list(ac_poly)
        monomial = sp.Mul(*[v ** e for v, e in zip(BD, mon)])
        out.append((int(content), monomial, [(sp.expand(f), e) for f, e in factors]))
    return out


def linear_vector(f):
    """f's integer coefficients over a0, a1, a2, c0, c1, c2 when f is a linear form of two or more
    terms (a factor worth a variable of its own), else None."""
    p = sp.Poly(f, *AC)
    if len(p.terms()) < 2 or any(sum(e) != 1 for e, _ in p.terms()):
        return None
    return tuple(int(p.coeff_monomial(v)) for v in AC)


def negated(vec):
    return tuple(-x for x in vec)


class LinearForms:
    """Linear forms in a and c as DAG nodes, each one operation on two nodes available before it (the
    variables and the forms built so far): P + Q, P - Q, or P + 2Q, P - 2Q as an fma. A form that is no
    such pair is built from its residual to the nearest available form first. pool maps a coefficient
    vector to the node whose value it is."""

    def __init__(self):
        self.pool = {tuple(int(i == j) for j in range(len(AC))): ("var", str(v)) for i, v in enumerate(AC)}

    def lookup(self, vec):
        """(node, s) with value(node) = s * vec, or None."""
        if vec in self.pool:
            return self.pool[vec], 1
        if negated(vec) in self.pool:
            return self.pool[negated(vec)], -1
        return None

    def build(self, vec):
        """Makes vec or -vec available."""
        if self.lookup(vec):
            return
        splits = []  # vec = s P + alpha r for an available P = pool[p]
        for p in list(self.pool):
            for s in (1, -1):
                for alpha in (1, -1, 2, -2):
                    r = [x - s * y for x, y in zip(vec, p)]
                    if any(x % alpha for x in r):
                        continue
                    r = tuple(x // alpha for x in r)
                    nonzero = sum(1 for x in r if x)
                    # the residual must be available or shorter than vec, so that the recursion ends
                    if any(r) and (self.lookup(r) is not None or nonzero < sum(1 for x in vec if x)):
                        splits.append((self.lookup(r) is None, nonzero, abs(alpha), p, s, alpha, r))
        if not splits:
            raise SystemExit(f"no split of the linear form {vec}")
        _, _, _, p, s, alpha, r = min(splits)
        self.build(r)
        node_r, s_r = self.lookup(r)
        # vec = s (P + beta R) with beta = s alpha s_r, so the node P + beta R has the value s vec
        beta, node_p = s * alpha * s_r, self.pool[p]
        if beta == 1:
            node = ("add", node_p, node_r)
        elif beta == -1:
            node = ("sub", node_p, node_r)
        else:
            node = ("fma", node_r, ("const", beta), node_p)
        self.pool[vec if s == 1 else negated(vec)] = node


def negated_node(key):
    """A node of value -value(key): free for a difference (by swapping its operands or fma for fnma),
    one negation otherwise."""
    op, args = key[0], key[1:]
    if op == "sub":
        return ("sub", args[1], args[0])
    if op == "fms":
        return ("fnma", args[0], args[1], args[2])
    if op == "fnma":
        return ("fms", args[0], args[1], args[2])
    if op == "neg":
        return args[0]
    return ("neg", key)


def with_scale_signs(quadric):
    """The quadric's three (scale, key) with the scales (s, 2s, 4s) of one sign s = +-1 the kernel's
    form needs: a coefficient whose scale has the other sign is negated."""
    sign = 1 if quadric[2][0] > 0 else -1
    return [(s, key) if s * sign > 0 else (-s, negated_node(key)) for s, key in quadric]


def substitute(roots, mapping):
    """The roots with the nodes in mapping replaced."""
    memo = {}

    def rw(key):
        if key in mapping:
            return mapping[key]
        if not isinstance(key, tuple) or key[0] in ("var", "const"):
            return key
        if key not in memo:
            memo[key] = (key[0],) + tuple(rw(a) for a in key[1:])
        return memo[key]

    return [[(s, rw(key) if key is not None else None) for s, key in q] for q in roots]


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


def evaluate_dag(key, value):
    """the sympy expression of a DAG node (memoized in `value`)"""
    if key not in value:
        op, args = key[0], key[1:]
        if op == "var":
            value[key] = SYMS[args[0]]
        elif op == "const":
            value[key] = sp.nsimplify(args[0])
        else:
            v = [evaluate_dag(a, value) for a in args]
            value[key] = {"mul": lambda: v[0] * v[1], "add": lambda: v[0] + v[1], "sub": lambda: v[0] - v[1],
                          "neg": lambda: -v[0], "twice": lambda: 2 * v[0], "fma": lambda: v[0] * v[1] + v[2],
                          "fms": lambda: v[0] * v[1] - v[2], "fnma": lambda: v[2] - v[0] * v[1]}[op]()
    return value[key]


def check_dag(roots, polys):
    """every root expands exactly to its appendix polynomial"""
    value = {}
    for q, targets in zip(roots, target_polys(polys)):
        for (s, key), target in zip(q, targets):
            got = s * (1 if key is None else evaluate_dag(key, value))
            if sp.expand(got - target) != 0:
                raise SystemExit("the generated DAG does not expand to the appendix polynomial")


def shared_linear_forms(factored):
    """the linear forms of the factored coefficients, built once each (LinearForms), and the pool keys of
    those that become variables L0, L1, ... of the Horner schemes"""
    vectors = {linear_vector(f) for q in factored for c in q for _, _, fs in c for f, _ in fs}
    vectors.discard(None)
    forms = LinearForms()
    for vec in sorted(vectors, key=lambda v: (sum(1 for x in v if x), v)):
        forms.build(vec)
    keys = [v for v in forms.pool if forms.lookup(v)[0][0] != "var" and (v in vectors or negated(v) in vectors)]
    return forms, keys


def build(polys):
    """The DAG's twelve roots (scale, key), with the products by -2 folded, checked to expand exactly
    to the appendix polynomials."""
    factored = [[factored_terms(c) for c in q] for q in target_polys(polys)]
    forms, keys = shared_linear_forms(factored)
    # the forms become variables L0, L1, ... (one per node, so value(Lk) is the pool vector) of the Horner
    # schemes, and their nodes replace them afterwards
    forms_vars = [sp.Symbol(f"L{k}") for k in range(len(keys))]
    index = {v: k for k, v in enumerate(keys)}

    def as_variable(f):
        vec = linear_vector(f)
        if vec is None:
            return f
        return forms_vars[index[vec]] if vec in index else -forms_vars[index[negated(vec)]]

    names = NAMES + [str(v) for v in forms_vars]
    syms = [SYMS[n] for n in NAMES] + forms_vars
    dag = Dag(names)
    roots = []
    for q in factored:
        exprs = [sum(k * m * sp.Mul(*[as_variable(f) ** e for f, e in fs]) for k, m, fs in c) for c in q]
        roots.append([dag.emit(poly_terms(sp.expand(e), syms)) for e in exprs])
    roots = substitute(roots, {("var", str(v)): forms.pool[key] for v, key in zip(forms_vars, keys)})
    roots = fold_minus_two([with_scale_signs(q) for q in roots])
    check_dag(roots, polys)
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
    out.append("// DAG. Grouped by their monomials in b and d, the coefficients' parts in a and c factor, mostly into")
    out.append("// linear forms such as a2 + c0 - c1, shared across the twelve and computed first, each one addition")
    out.append("// from the variables or the forms before it. In a, b, c, d and those forms the coefficients are")
    out.append("// multivariate Horner schemes (fma(v, p, q) = v*p + q, fms(v, p, q) = v*p - q) in which each")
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
