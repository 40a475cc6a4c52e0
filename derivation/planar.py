"""Planar multibody kinematics in phasor form, and the equations of motion they give.

A planar vector is a sum of terms ``c * f * e(theta + k pi/2)`` with ``e(a) = (cos a, sin a)``:
``c`` a coefficient free of coordinates, ``f`` an optional translation coordinate (``x * e(0)``
is the vector (x, 0)), ``theta`` an optional angle coordinate and ``k`` a whole number of
quarter turns. Partial derivatives, dot and cross products of such sums are then exact
bookkeeping, with no call to ``sympy.diff`` and no trigonometric simplification:

    d/d theta  e(theta + k pi/2) = e(theta + (k+1) pi/2),
    e(a + j pi/2) . e(b + k pi/2) = cos(a - b + (j-k) pi/2).

Dot products are collected by their trigonometric factor (``cos(phi_i - phi_j)``,
``sin(phi_i - phi_j)``, ...) before any SymPy ``Add`` is built, so the mass matrix of an
n-link chain in absolute angles comes out as one compact ``(sum of masses) cos(phi_i - phi_j)``
per entry, and the derivation costs O(n^3) cheap operations rather than O(n^3) SymPy
differentiations of growing sums.

Equations of motion (Kane's form of Lagrange's equations, holonomic, scleronomic):

    M(q) q'' = Q(q, q') - b(q, q'),
    M_kl = sum_bodies  m w_k . w_l + J (d theta_b/d q_k)(d theta_b/d q_l),
    b_k  = sum_bodies  m w_k . (sum_ij  d w_i/d q_j  q'_i q'_j)
                       + m' v . w_k - (dm/dq_k) |v|^2 / 2  +  J' omega [k = b] - (dJ/dq_k) omega^2 / 2,

where ``w_k = d r/d q_k`` is the velocity Jacobian column of a body's centre of mass, ``v``
its velocity, ``theta_b`` its attitude (a coordinate plus a constant, so it adds no
velocity-product term) and ``omega`` its rate. The second line is Lagrange's equations for a
mass m(q) and inertia J(q) that depend on the coordinates (the links of a probe whose deployed
length is a coordinate); ``m' = sum_j (dm/dq_j) q'_j``. It vanishes for constant bodies.
"""

from __future__ import annotations

import math
import re
from collections import defaultdict
from dataclasses import dataclass, field
from functools import lru_cache

import sympy as sp
from sympy.core.basic import ordering_of_classes
from sympy.external.gmpy import MPQ  # gmpy2's mpq when installed, else SymPy's pure-Python one


@dataclass(frozen=True)
class Term:
    """``coef * factor * e(angle + quarter pi/2)``; ``factor`` and ``angle`` may be None."""

    coef: sp.Expr
    factor: sp.Symbol | None = None
    angle: sp.Symbol | None = None
    quarter: int = 0


@dataclass(frozen=True)
class Vec:
    """A planar vector: a sum of phasor terms."""

    terms: tuple[Term, ...] = ()

    def __add__(self, other: "Vec") -> "Vec":
        return Vec(self.terms + other.terms)

    def __sub__(self, other: "Vec") -> "Vec":
        return self + other.scale(-1)

    def scale(self, k) -> "Vec":
        return Vec(tuple(Term(k * t.coef, t.factor, t.angle, t.quarter) for t in self.terms))

    def turn(self, quarters: int) -> "Vec":
        """Rotate by ``quarters`` quarter turns."""
        return Vec(tuple(Term(t.coef, t.factor, t.angle, (t.quarter + quarters) % 4) for t in self.terms))

    def diff(self, q: sp.Symbol) -> "Vec":
        out = []
        for t in self.terms:
            if t.factor is q:
                out.append(Term(t.coef, None, t.angle, t.quarter))
            if t.angle is q:
                out.append(Term(t.coef, t.factor, t.angle, (t.quarter + 1) % 4))
        return Vec(tuple(out))

    def components(self) -> tuple[sp.Expr, sp.Expr]:
        return dot(self, along(1)).expr(), dot(self, along(1, quarter=1)).expr()


def along(length, angle: sp.Symbol | None = None, quarter: int = 0, factor: sp.Symbol | None = None) -> Vec:
    """``length * factor * e(angle + quarter pi/2)``; ``factor`` a coordinate (a deployed
    length) or None."""
    return Vec((Term(sp.sympify(length), factor, angle, quarter % 4),))


def cartesian(x: sp.Symbol, y: sp.Symbol) -> Vec:
    """The vector (x, y) of two translation coordinates."""
    return Vec((Term(sp.S.One, x, None, 0), Term(sp.S.One, y, None, 1)))


class TrigSum:
    """A scalar ``sum coef * trig(a - b)`` kept grouped by its trigonometric factor.

    Keys are ``("1", None, None)``, ``("cos", a, b)`` or ``("sin", a, b)`` with ``a`` before
    ``b`` in natural name order (either may be None, meaning angle 0), so that cos(a - b) and
    cos(b - a) meet under one key.

    Coefficients that are a rational times a product of symbol powers (nearly all of them)
    are summed exactly, with no SymPy arithmetic: as integers in ``integers[scale][code]``,
    ``code`` an interned (key, monomial) pair (:class:`_Interned`) and ``scale`` the rational
    that the integers multiply (see :func:`accumulate`); any other coefficient is kept as an
    expression in ``parts``. :meth:`expr` adds both the way ``sympy.Add`` would (collecting
    like terms the same way whichever way they arrive), so the result is the expression the
    plain SymPy sum would give.
    """

    def __init__(self):
        self.parts: dict[tuple, list[sp.Expr]] = defaultdict(list)
        self.integers: dict[MPQ, dict[int, int]] = {}

    def add_product(self, coef: sp.Expr, a: sp.Symbol | None, b: sp.Symbol | None, k: int) -> None:
        """Add ``coef * cos(a - b + k pi/2)``."""
        placed = _place(a, b, k)
        if placed:
            key, sign = placed
            self.parts[key].append(coef if sign == 1 else -coef)

    def monomials(self) -> dict[tuple, dict[sp.Expr, MPQ]]:
        """The exact rational coefficient of each monomial, by key."""
        intern = _INTERNED
        shift, mask = intern.SHIFT, (1 << intern.SHIFT) - 1
        out: dict[tuple, dict[sp.Expr, MPQ]] = {}
        for scale, ints in self.integers.items():
            for code, n in ints.items():
                if n:
                    d = out.setdefault(intern.keys[code >> shift], {})
                    m = intern.monomials[code & mask]
                    d[m] = d[m] + scale * n if m in d else scale * n
        return out

    def expr(self) -> sp.Expr:
        monomials = self.monomials()
        out = []
        for key in dict.fromkeys([*self.parts, *monomials]):
            c = _coefficient(monomials.get(key, {}), self.parts.get(key, ()))
            if c == 0:
                continue
            func, a, b = key
            out.append(c if func == "1" else _times_trig(c, func, a, b))
        return _add(out)


def _coefficient(monomials: dict[sp.Expr, MPQ], parts: list[sp.Expr]) -> sp.Expr:
    """The sum of the coefficients filed under one key, memoised by content: the bodies of a
    chain share most of their sums."""
    content = (tuple((m, r) for m, r in monomials.items() if r), tuple(parts))
    try:
        return _SUMS[content]
    except KeyError:
        out = _SUMS[content] = _add([_scaled(r, m) for m, r in content[0]] + list(content[1]))
        return out


#: content of a coefficient -> its SymPy sum (see :meth:`TrigSum.coefficient`)
_SUMS: dict[tuple, sp.Expr] = {}


@lru_cache(maxsize=None)
def _times_trig(c: sp.Expr, func: str, a: sp.Symbol | None, b: sp.Symbol | None) -> sp.Expr:
    """``c * cos(a - b)`` or ``c * sin(a - b)``, memoised like the sums."""
    return _mul([c, _trig(func, a, b)])


def _mul(factors: list[sp.Expr]) -> sp.Expr:
    """``sympy.Mul(*factors)``, built directly when there is nothing to combine.

    Mul's flattening splices products in, multiplies the numbers, adds the exponents of equal
    bases, distributes a number over a lone sum, and sorts the rest in canonical order after
    the number. When the factors (products spliced) are rationals and symbols, integer powers
    of symbols, sums and functions, all with distinct bases, and no lone sum is left with a
    number, that is: the rationals' product followed by the rest in canonical order
    (:func:`_sort_key`). Anything else goes to ``sympy.Mul``.
    """
    coeff, rest, bases = sp.S.One, [], set()
    for f in factors:
        for g in (f.args if f.is_Mul else (f,)):
            if g.is_Rational:
                coeff *= g
                continue
            if g.is_Symbol or g.is_Add or (g.is_Function and g.func is not sp.exp):
                base = g
            elif g.is_Pow and g.base.is_Symbol and g.exp.is_Integer:
                base = g.base
            else:
                return sp.Mul(*factors)
            if base in bases or not g.is_commutative:
                return sp.Mul(*factors)
            bases.add(base)
            rest.append(g)
    if not rest or coeff is sp.S.Zero or (coeff is not sp.S.One and len(rest) == 1 and rest[0].is_Add):
        return sp.Mul(*factors)
    rest.sort(key=_sort_key)
    if coeff is sp.S.One:
        return rest[0] if len(rest) == 1 else sp.Mul._from_args(rest, is_commutative=True)
    return sp.Mul._from_args([coeff, *rest], is_commutative=True)


_CLASS_RANK = {name: i for i, name in enumerate(ordering_of_classes)}
_SORT_KEYS: dict[sp.Basic, tuple] = {}


def _sort_key(e: sp.Basic) -> tuple:
    """A key whose order is that of ``Basic.compare``, SymPy's canonical order of the
    arguments of a sum or product: class (by ``ordering_of_classes``, unknown classes after
    the known ones by name), then the length of the hashable content, then its items in
    turn. Memoised, and compared as plain tuples, where ``compare`` recurses in Python on
    every comparison of a sort."""
    try:
        return _SORT_KEYS[e]
    except KeyError:
        pass
    name = type(e).__name__
    rank = _CLASS_RANK.get(name)
    content = e._hashable_content()
    items = []
    for x in content:
        if isinstance(x, sp.Basic):
            items.append(_sort_key(x))
        elif isinstance(x, frozenset):  # compare() makes a Basic of it; none occur here
            raise TypeError(f"no sort key for a frozenset in {name}")
        else:  # names, integers, assumption pairs: compared as Python values, as compare() does
            items.append(x)
    key = _SORT_KEYS[e] = ((rank, "") if rank is not None else (len(ordering_of_classes) + 1, name),
                           len(content), tuple(items))
    return key


def _add(terms: list[sp.Expr]) -> sp.Expr:
    """``sympy.Add(*terms)``, built directly when the terms need no collecting.

    Add's flattening splits each term into a number and the rest, sums the numbers and the
    terms with the same rest, and sorts the result in canonical order with the numbers'
    sum first. When the terms (with the terms of any sum among them spliced in) are
    rationals and terms with distinct rests, that is: the terms in canonical order (
    :func:`_sort_key`) after the sum of the rationals. Anything else goes to ``sympy.Add``.
    """
    flat = []
    for t in terms:
        if t.is_Add:
            flat.extend(t.args)
        else:
            flat.append(t)
    number, rest, seen = sp.S.Zero, [], set()
    for t in flat:
        if t.is_Rational:
            number += t
            continue
        if not (t.is_Symbol or t.is_Mul or t.is_Pow or t.is_Function) or not t.is_commutative:
            return sp.Add(*terms)
        part = t.as_coeff_Mul()[1]
        if part in seen or (t.is_Pow and not t.base.is_Symbol):
            return sp.Add(*terms)
        seen.add(part)
        rest.append(t)
    if not rest:
        return number
    try:
        rest.sort(key=_sort_key)
    except TypeError:
        return sp.Add(*terms)
    if number is not sp.S.Zero:
        rest.insert(0, number)
    return rest[0] if len(rest) == 1 else sp.Add._from_args(rest, is_commutative=True)


def _scaled(r: MPQ, monomial: sp.Expr) -> sp.Expr:
    """``r * monomial`` as ``sympy.Mul`` would build it, without its flattening: a monomial
    from :func:`_as_monomial` has no numeric factor and its factors are already in canonical
    order, so the product is the rational followed by those factors."""
    c = sp.Rational(int(r.numerator), int(r.denominator))
    if monomial is sp.S.One:
        return c
    if c is sp.S.One:
        return monomial
    factors = monomial.args if monomial.is_Mul else (monomial,)
    return sp.Mul._from_args((c, *factors), is_commutative=True)


def _place(a: sp.Symbol | None, b: sp.Symbol | None, k: int) -> tuple[tuple, int] | None:
    """Key and sign under which ``cos(a - b + k pi/2)`` is filed; None when it is 0."""
    k %= 4
    if a is b:
        # cos(k pi/2): 1, 0, -1, 0
        return (("1", None, None), 1 if k == 0 else -1) if k % 2 == 0 else None
    func, sign = (("cos", 1), ("sin", -1), ("cos", -1), ("sin", 1))[k]  # of (a - b)
    if _rank(a) > _rank(b):
        a, b = b, a
        if func == "sin":
            sign = -sign
    return (func, a, b), sign


@lru_cache(maxsize=None)
def _trig(func: str, a: sp.Symbol | None, b: sp.Symbol | None) -> sp.Expr:
    """cos(a - b) or sin(a - b) as SymPy evaluates them, built unevaluated.

    For the difference of two distinct plain symbols (or one symbol) the only rule of
    ``cos.eval`` / ``sin.eval`` that applies is the argument's sign normalisation,
    cos(-x) = cos(x) and sin(-x) = -sin(x); applying it here skips the rest of the
    evaluation (pi multiples, assumptions), which cost most of a millisecond per pair.
    The sign is SymPy's ``could_extract_minus_sign``: true for -b; for a - b (one positive
    and one negative term) its tie-break, the sort keys of a - b and b - a, which for two
    plain symbols comes down to their names: true when a's name sorts after b's.
    """
    if a is None:
        arg, flip = b, True  # -b, normalised to b
    elif b is None:
        arg, flip = a, False
    else:
        flip = a.name > b.name
        arg = b - a if flip else a - b
    if func == "cos":
        return sp.cos(arg, evaluate=False)
    return -sp.sin(arg, evaluate=False) if flip else sp.sin(arg, evaluate=False)


@lru_cache(maxsize=None)
def _rank(s: sp.Symbol | None) -> tuple:
    """Natural order of angle symbols (phi_2 before phi_10); None (angle 0) first."""
    if s is None:
        return ()
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", s.name))


@lru_cache(maxsize=None)
def _as_monomial(coef: sp.Expr) -> tuple[MPQ, sp.Expr] | None:
    """``coef`` as (rational, product of integer powers of symbols), or None when it is not
    of that form (a sum, a function, a symbolic power)."""
    r, rest = coef.as_coeff_Mul()
    if not r.is_Rational:
        return None
    factors = rest.args if rest.is_Mul else () if rest is sp.S.One else (rest,)
    if all(f.is_Symbol or (f.is_Pow and f.base.is_Symbol and f.exp.is_Integer) for f in factors):
        return MPQ(int(r.p), int(r.q)), rest
    return None


@lru_cache(maxsize=None)
def _times(*factors: sp.Expr | None) -> sp.Expr:
    """Product of monomials (None is 1), memoised: the same few products recur for every
    pair of terms of every body."""
    return sp.Mul(*[f for f in factors if f is not None])


class _Interned:
    """Small integers for the monomials, trigonometric keys and angles of :func:`accumulate`,
    and its memo tables over them: the same few products and angle pairs recur for every pair
    of terms of every body, and integer keys hash in C."""

    SHIFT = 24  # bits of a monomial or angle code in a packed table key

    def __init__(self):
        self.monomials: list[sp.Expr] = []
        self.monomial_ids: dict[sp.Expr, int] = {}
        self.keys: list[tuple] = []
        self.key_ids: dict[tuple, int] = {}
        self.angles: list[sp.Symbol | None] = []
        self.angle_ids: dict[sp.Symbol | None, int] = {}
        self.products: dict[int, int] = {}
        self.placed: dict[int, tuple[int, int] | None] = {}

    def monomial(self, m: sp.Expr) -> int:
        i = self.monomial_ids.get(m)
        if i is None:
            i = self.monomial_ids[m] = len(self.monomials)
            self.monomials.append(m)
        return i

    def angle_code(self, angle: sp.Symbol | None, quarter: int) -> int:
        i = self.angle_ids.get(angle)
        if i is None:
            i = self.angle_ids[angle] = len(self.angles)
            self.angles.append(angle)
        return 4 * i + quarter % 4

    def product(self, i: int, j: int) -> int:
        """Id of monomial i times monomial j."""
        key = (i << self.SHIFT) | j
        out = self.products.get(key)
        if out is None:
            out = self.products[key] = self.monomial(_times(self.monomials[i], self.monomials[j]))
        return out

    def place(self, a: int, b: int) -> tuple[int, int] | None:
        """(key id, sign) of e(angle a) . e(angle b), angle codes from :meth:`angle_code`;
        None when it vanishes."""
        code = (a << self.SHIFT) | b
        try:
            return self.placed[code]
        except KeyError:
            placed = _place(self.angles[a >> 2], self.angles[b >> 2], (a & 3) - (b & 3))
            if placed is not None:
                key, sign = placed
                i = self.key_ids.get(key)
                if i is None:
                    i = self.key_ids[key] = len(self.keys)
                    self.keys.append(key)
                placed = (i, sign)
            self.placed[code] = placed
            return placed


_INTERNED = _Interned()


def _packed(v: Vec) -> tuple[int, list[tuple[int, int, int, int]], list[int]]:
    """``v`` for :func:`accumulate`: (common denominator D, [(index, numerator over D,
    monomial id, angle code)] of its terms whose coefficient is a monomial (the coefficient
    times the factor being numerator / D times the monomial), [indices of the other terms]).
    """
    try:
        return v.__dict__["_packed"]
    except KeyError:
        pass
    fast, slow = [], []
    dens = []
    for i, t in enumerate(v.terms):
        m = _as_monomial(t.coef)
        if m is None:
            slow.append(i)
            continue
        r, mono = m
        dens.append(int(r.denominator))
        fast.append((i, r, _INTERNED.monomial(_times(mono, t.factor)), _INTERNED.angle_code(t.angle, t.quarter)))
    d = math.lcm(*dens) if dens else 1
    out = v.__dict__["_packed"] = (d, [(i, int(r.numerator) * (d // int(r.denominator)), m, a) for i, r, m, a in fast],
                                   slow)
    return out


def accumulate(acc: TrigSum, u: Vec, v: Vec, weight=sp.S.One) -> None:
    """acc += weight * (u . v).

    A square ``u . u`` (speeds squared, polar moments) visits each unordered pair of terms
    once, the cross pairs counted twice: half the products, the same sums.

    Pairs of terms whose coefficients are monomials (nearly all) cost one product and one
    sum of integers: numerators over each vector's common denominator, gathered per
    (trigonometric key, monomial) in ``acc.integers`` under the rational that scales them
    (weight / both denominators: the same for most bodies of a chain, so the bodies' sums
    meet there) and turned into rationals once, when the sum is built. The monomial
    products and keys are read from memo tables (:class:`_Interned`). Pairs with any
    other coefficient are multiplied out in SymPy.
    """
    weight = sp.sympify(weight)
    w = _as_monomial(weight)
    square = u is v
    du, fast_u, slow_u = _packed(u)
    dv, fast_v, slow_v = (du, fast_u, slow_u) if square else _packed(v)
    if w is None:  # every pair the slow way
        slow_u, slow_v, fast_u = range(len(u.terms)), range(len(v.terms)), []
    if fast_u:
        scale = w[0] / (du * dv)
        gathered = acc.integers.setdefault(scale, {})
        intern = _INTERNED
        shift = intern.SHIFT
        placed, place, product = intern.placed, intern.place, intern.product
        w_id = intern.monomial(w[1])
        for a, (i, ns, ms, cs) in enumerate(fast_u):
            m_ws = product(w_id, ms)
            row = fast_v[a:] if square else fast_v
            for b, (j, nt, mt, ct) in enumerate(row):
                code = (cs << shift) | ct
                pl = placed[code] if code in placed else place(cs, ct)
                if pl is None:
                    continue
                k, sign = pl
                x = (k << shift) | product(m_ws, mt)
                n = ns * nt if sign == 1 else -ns * nt
                gathered[x] = gathered.get(x, 0) + (2 * n if square and b else n)
    if not (slow_u or slow_v):
        return
    fast_j = {j for j, *_ in fast_v} if w is not None else set()
    fast_i = {i for i, *_ in fast_u}
    for i in range(len(u.terms)):
        s = u.terms[i]
        for j in range(i if square else 0, len(v.terms)):
            if i in fast_i and j in fast_j:
                continue
            t = v.terms[j]
            coef = weight * s.coef * t.coef
            if s.factor is not None:
                coef *= s.factor
            if t.factor is not None:
                coef *= t.factor
            for _ in range(2 if square and j > i else 1):
                acc.add_product(coef, s.angle, t.angle, s.quarter - t.quarter)


def _gradient(f: sp.Expr, q: list[sp.Symbol]) -> list[sp.Expr]:
    """d f / d q_k for every k; zero, without ``sympy.diff``, for a coordinate f does not contain."""
    free = f.free_symbols
    return [sp.diff(f, qk) if qk in free else sp.S.Zero for qk in q]


def dot(u: Vec, v: Vec) -> TrigSum:
    acc = TrigSum()
    accumulate(acc, u, v)
    return acc


def cross(u: Vec, v: Vec) -> TrigSum:
    """z-component of u x v: e(a) x e(b) = sin(b - a) = e(a) . e(b - pi/2)."""
    return dot(u, v.turn(-1))


@dataclass(frozen=True)
class Body:
    """A rigid body of the plane: mass, inertia about its centre, centre position, and the
    coordinate its attitude follows (attitude = that coordinate + a constant)."""

    name: str
    mass: sp.Expr
    inertia: sp.Expr
    centre: Vec
    attitude: sp.Symbol


@dataclass
class System:
    """Bodies over generalised coordinates ``q`` with speeds ``qd``."""

    q: list[sp.Symbol]
    qd: list[sp.Symbol]
    bodies: list[Body] = field(default_factory=list)

    def new_sum(self) -> TrigSum:
        return TrigSum()

    def jacobian(self, r: Vec) -> list[Vec]:
        return [r.diff(qk) for qk in self.q]

    def velocity(self, r: Vec) -> Vec:
        v = Vec()
        for w, qdk in zip(self.jacobian(r), self.qd):
            v = v + w.scale(qdk)
        return v

    def rate(self, grad: list[sp.Expr]) -> sp.Expr:
        """d/dt of a scalar function of q with gradient ``grad``."""
        return sp.Add(*[g * qdk for g, qdk in zip(grad, self.qd) if g != 0])

    def gradient_of_dot(self, u: Vec, v: Vec) -> list[sp.Expr]:
        """d(u . v)/d q_k for every k, by the product rule on the phasor terms."""
        out = []
        for qk in self.q:
            acc = self.new_sum()
            accumulate(acc, u.diff(qk), v)
            accumulate(acc, u, v.diff(qk))
            out.append(acc.expr())
        return out

    def mass_matrix(self) -> sp.Matrix:
        n = len(self.q)
        sums = {(k, l): self.new_sum() for k in range(n) for l in range(k, n)}
        for body in self.bodies:
            w = self.jacobian(body.centre)
            for k in range(n):
                if not w[k].terms:
                    continue
                for l in range(k, n):
                    if w[l].terms:
                        accumulate(sums[k, l], w[k], w[l], body.mass)
            j = self.q.index(body.attitude)
            sums[j, j].parts[("1", None, None)].append(body.inertia)
        M = sp.zeros(n, n)
        for (k, l), acc in sums.items():
            M[k, l] = M[l, k] = acc.expr()
        return M

    def velocity_product_forces(self) -> sp.Matrix:
        """b(q, qd): the generalised inertia forces that do not multiply q''."""
        n = len(self.q)
        sums = [self.new_sum() for _ in range(n)]
        for body in self.bodies:
            w = self.jacobian(body.centre)
            bias = Vec()
            for i in range(n):
                for j in range(n):
                    dwij = w[i].diff(self.q[j])
                    if dwij.terms:
                        bias = bias + dwij.scale(self.qd[i] * self.qd[j])
            if bias.terms:
                for k in range(n):
                    if w[k].terms:
                        accumulate(sums[k], w[k], bias, body.mass)
            self._variable_inertia_forces(body, w, sums)
        return sp.Matrix([s.expr() for s in sums])

    def _variable_inertia_forces(self, body: Body, w: list[Vec], sums: list[TrigSum]) -> None:
        """The terms of b from a mass and inertia that depend on q (see the module docstring)."""
        dm = _gradient(body.mass, self.q)
        if any(d != 0 for d in dm):
            v = self.velocity(body.centre)
            m_rate = sp.Add(*[d * qdk for d, qdk in zip(dm, self.qd)])
            speed2 = dot(v, v).expr()
            for k in range(len(self.q)):
                if w[k].terms:
                    accumulate(sums[k], w[k], v, m_rate)
                if dm[k] != 0:
                    sums[k].parts[("1", None, None)].append(-dm[k] * speed2 / 2)
        dJ = _gradient(body.inertia, self.q)
        if any(d != 0 for d in dJ):
            j = self.q.index(body.attitude)
            omega = self.qd[j]
            sums[j].parts[("1", None, None)].append(sp.Add(*[d * qdk for d, qdk in zip(dJ, self.qd)]) * omega)
            for k, d in enumerate(dJ):
                if d != 0:
                    sums[k].parts[("1", None, None)].append(-d * omega**2 / 2)

    def kinetic_energy(self, M: sp.Matrix) -> sp.Expr:
        """T = qd' M qd / 2, from the mass matrix (O(n^2) terms)."""
        n = len(self.q)
        terms = []
        for k in range(n):
            if M[k, k] != 0:
                terms.append(_mul([M[k, k], self.qd[k] ** 2, sp.S.Half]))
            for l in range(k + 1, n):
                if M[k, l] != 0:
                    terms.append(_mul([M[k, l], self.qd[k], self.qd[l]]))
        return _add(terms)

    def momentum(self) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
        """Linear momentum (px, py) and angular momentum about the origin."""
        px, py, H = self.new_sum(), self.new_sum(), self.new_sum()
        for body in self.bodies:
            v = self.velocity(body.centre)
            accumulate(px, v, along(1), body.mass)
            accumulate(py, v, along(1, quarter=1), body.mass)
            accumulate(H, body.centre, v.turn(-1), body.mass)
            H.parts[("1", None, None)].append(body.inertia * self.qd[self.q.index(body.attitude)])
        return px.expr(), py.expr(), H.expr()

    def mass_properties(self) -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
        """Total mass, centre of mass (x, y) and polar moment of inertia about the origin."""
        total = sp.Add(*[b.mass for b in self.bodies])
        gx, gy, polar = self.new_sum(), self.new_sum(), self.new_sum()
        for body in self.bodies:
            accumulate(gx, body.centre, along(1), body.mass)
            accumulate(gy, body.centre, along(1, quarter=1), body.mass)
            accumulate(polar, body.centre, body.centre, body.mass)
            polar.parts[("1", None, None)].append(body.inertia)
        return total, gx.expr() / total, gy.expr() / total, polar.expr()
