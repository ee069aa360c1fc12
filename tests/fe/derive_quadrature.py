#!/usr/bin/env python3
"""Refine the symmetric simplex quadrature rules tabulated in common/src/fe/quadrature_rules.cpp.

Not run by ctest: it documents how the tabulated digits were produced. Each rule is a set of
symmetry orbits (barycentric) with unknown parameters and weights, started from the published
values (Dunavant 1985, Keast 1986, Walkington 2000) and refined by Gauss-Newton in 40-digit
arithmetic on the moment equations  sum_q w_q xi_q^alpha = int_ref xi^alpha  for |alpha| <= degree.
Prints each rule's orbits to 17 significant digits, its residual, and the worst moment error of the
next degree (which must be far from zero, or the rule's degree is understated).

Usage: python3 tests/fe/derive_quadrature.py   (needs mpmath)
"""
import itertools
from math import factorial

import mpmath as mp

mp.mp.dps = 40


def orbit_points(dim, kind, params):
    """Barycentric points of one orbit of the simplex symmetry group."""
    if dim == 2:
        if kind == "S3":
            bary = [(mp.mpf(1) / 3,) * 3]
        elif kind == "S21":
            a, = params
            bary = set(itertools.permutations((a, a, 1 - 2 * a)))
        elif kind == "S111":
            a, b = params
            bary = set(itertools.permutations((a, b, 1 - a - b)))
    else:
        if kind == "S4":
            bary = [(mp.mpf(1) / 4,) * 4]
        elif kind == "S31":
            a, = params
            bary = set(itertools.permutations((a, a, a, 1 - 3 * a)))
        elif kind == "S22":
            a, = params
            bary = set(itertools.permutations((a, a, mp.mpf(1) / 2 - a, mp.mpf(1) / 2 - a)))
    return [tuple(p[1:]) for p in sorted(bary)]  # xi = (l1, l2[, l3])


def exact_moment(alpha):
    dim = len(alpha)
    num = 1
    for a in alpha:
        num *= factorial(a)
    return mp.mpf(num) / factorial(sum(alpha) + dim)


def monomials(dim, degree):
    return [a for a in itertools.product(range(degree + 1), repeat=dim) if sum(a) <= degree]


def expand(dim, orbits, x):
    """Unknown vector x -> list of (point, weight)."""
    pts, i = [], 0
    for kind, nparam in orbits:
        params = x[i:i + nparam]
        w = x[i + nparam]
        i += nparam + 1
        pts += [(p, w) for p in orbit_points(dim, kind, params)]
    return pts


def residual(dim, orbits, x, degree, match_p4=False):
    pts = expand(dim, orbits, x)
    res = []
    if match_p4:
        # Close an under-determined family with one more invariant: int sum_i l_i^4 exactly.
        s = sum(w * sum(l ** 4 for l in (1 - sum(p),) + p) for p, w in pts)
        res.append(s - (dim + 1) * exact_moment((4,) + (0,) * (dim - 1)))
    for alpha in monomials(dim, degree):
        s = mp.mpf(0)
        for p, w in pts:
            term = w
            for k, a in enumerate(alpha):
                term *= p[k] ** a
            s += term
        res.append(s - exact_moment(alpha))
    return res


def refine(dim, orbits, x0, degree, match_p4=False):
    x = [mp.mpf(v) for v in x0]
    for _ in range(30):
        r = mp.matrix(residual(dim, orbits, x, degree, match_p4))
        J = mp.matrix(len(r), len(x))
        for j in range(len(x)):
            h = mp.mpf(10) ** -25
            xp = list(x)
            xp[j] += h
            rp = residual(dim, orbits, xp, degree, match_p4)
            for i in range(len(r)):
                J[i, j] = (rp[i] - r[i]) / h
        dx = mp.lu_solve(J.T * J, -(J.T * r))
        x = [x[j] + dx[j] for j in range(len(x))]
        if mp.norm(dx) < mp.mpf(10) ** -35:
            break
    return x


RULES = [
    # dim, degree, orbits [(kind, number of parameters)], published start values (params, weight)
    (2, 1, [("S3", 0)], [0.5]),
    (2, 2, [("S21", 1)], [1 / 6, 1 / 6]),
    (2, 4, [("S21", 1), ("S21", 1)],
     [0.445948490915965, 0.223381589678011 / 2, 0.091576213509771, 0.109951743655322 / 2]),
    (2, 5, [("S3", 0), ("S21", 1), ("S21", 1)],
     [0.225 / 2, 0.101286507323456, 0.125939180544827 / 2, 0.470142064105115,
      0.132394152788506 / 2]),
    (2, 6, [("S21", 1), ("S21", 1), ("S111", 2)],
     [0.249286745170910, 0.116786275726379 / 2, 0.063089014491502, 0.050844906370207 / 2,
      0.053145049844817, 0.310352451033784, 0.082851075618374 / 2]),
    (3, 1, [("S4", 0)], [1 / 6]),
    (3, 2, [("S31", 1)], [0.1381966011250105, 1 / 24]),
    # Two S31 orbits: a one-parameter family of positive degree-3 rules, closed by match_p4.
    (3, 3, [("S31", 1), ("S31", 1)], [0.1, 0.02, 0.3, 0.02], True),
    (3, 5, [("S31", 1), ("S31", 1), ("S22", 1)],
     [0.0927352503108912, 0.01224884051939366, 0.3108859192633006, 0.01878132095300264,
      0.0455037041256496, 0.007091003462846911]),
]


def report(dim, degree, orbits, x):
    pts = expand(dim, orbits, x)
    r = residual(dim, orbits, x, degree)
    r_next = residual(dim, orbits, x, degree + 1)
    print(f"dim {dim} degree {degree}: {len(pts)} points, residual {mp.nstr(max(abs(v) for v in r), 3)},"
          f" degree {degree + 1} error {mp.nstr(max(abs(v) for v in r_next), 3)}")
    i = 0
    for kind, nparam in orbits:
        vals = ", ".join(mp.nstr(v, 17) for v in x[i:i + nparam + 1])
        print(f"  {kind}: {vals}")
        i += nparam + 1


if __name__ == "__main__":
    for dim, degree, orbits, x0, *match_p4 in RULES:
        report(dim, degree, orbits, refine(dim, orbits, x0, degree, bool(match_p4)))
