"""Discrete non-Euclidean shell: per-element energy, gradient and Hessian.

Paper: the plate energy the reduction starts from (see :mod:`energy`) on a triangulated
reference disk, for the normal-mode analysis the paper leaves to future work.

Discretization: discrete fundamental forms (Chen, Panetta, Schneider, Zorin 2018; libshell's
mid-edge-average formulation). On a face (v0, v1, v2), counter-clockwise on the reference
disk, with edge i opposite vertex i and v(3 + i) the vertex across edge i:

* first form ``a = [e1.e1, e1.e2, e2.e2]``, ``e1 = v1 - v0``, ``e2 = v2 - v0``;
* mid-edge normal ``m_i = unit(n + n_i)`` (face normal n, neighbour normal n_i); on a
  boundary edge there is no neighbour and ``m_i = n``;
* second form ``II = 2 [(m1 - m0).e1, (m1 - m0).e2, (m2 - m0).e2]``: the gradient of the
  mid-edge (Crouzeix–Raviart) interpolant of the normal, ``II = -dn . dX`` (``= n . X_ij``,
  the sign of :mod:`geometry`'s b for the orientation of its normal);
* energy ``E = Abar [(h/8) A(a - abar, a - abar) + (h^3/24) A(II - bbar, II - bbar)]`` with
  ``Abar = sqrt(det abar)/2`` and the plate tensor of :mod:`energy` on ``abar``: the ESK
  density of the reduction, face by face, in the face's edge basis.

The reference forms ``abar`` (from the reference metric's edge lengths) and ``bbar``
(``delta`` times the discrete II of the preferred surface) are the runtime's inputs.

Gradient and Hessian: a symbolic second-order chain rule. Each step (cross product, unit
vector, sum, energy of the forms) is differentiated locally by SymPy and composed with the
jets of its inputs; the steps are emitted as stages of one kernel (derivatives of the
composite are never expanded, which SymPy cannot do in reasonable time).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from . import dimensions as dim
from . import energy
from .energy import Y, h, nu, plate_form
from .record import Derivation, Kernel, identity

SECTION = "shell"
SLOTS = 6  # the face's three vertices, then the three across its edges
COORDS = tuple(tuple(sp.Symbol(f"{axis}{v}", real=True) for axis in "xyz") for v in range(SLOTS))
ABAR = sp.symbols("abar_11 abar_12 abar_22", real=True)
BBAR = sp.symbols("bbar_11 bbar_12 bbar_22", real=True)
L0, L1, L2 = sp.symbols("l0 l1 l2", positive=True)  # reference lengths of the edges
PARAMETERS = ABAR + BBAR + (h, Y, nu)
# Element kinds: which slots exist. "boundary": edge 0 (v1 v2) lies on the plate's edge.
KINDS = {"interior": (0, 1, 2, 3, 4, 5), "boundary": (0, 1, 2, 4, 5)}


def vec(slot):
    return sp.Matrix(COORDS[slot])


def unit(v):
    return v / sp.sqrt(v.dot(v))


def sym2(components):
    a11, a12, a22 = components
    return sp.Matrix([[a11, a12], [a12, a22]])


FORMS = sp.symbols("a_11 a_12 a_22 II_11 II_12 II_22", real=True)


def fundamental_forms(m, v):
    """(a, II) components (11, 12, 22) from the mid-edge normals and the face's vertices."""
    e1, e2 = v[1] - v[0], v[2] - v[0]
    return (e1.dot(e1), e1.dot(e2), e2.dot(e2),
            2 * (m[1] - m[0]).dot(e1), 2 * (m[1] - m[0]).dot(e2), 2 * (m[2] - m[0]).dot(e2))


def energy_of_forms(forms=FORMS):
    """E = Abar [(h/8) A(a - abar) + (h^3/24) A(II - bbar)] of one face."""
    abar = sym2(ABAR)
    inverse = abar.adjugate() / abar.det()
    area = sp.sqrt(abar.det()) / 2
    stretching = h / 8 * plate_form(sym2(forms[:3]) - abar, inverse)
    bending = h**3 / 24 * plate_form(sym2(forms[3:]) - sym2(BBAR), inverse)
    return area * (stretching + bending)


def face_normals(kind):
    """Unit normals of the face and of its neighbours (None across a boundary edge)."""
    neighbours = ((2, 1, 3), (0, 2, 4), (1, 0, 5))  # counter-clockwise, sharing edge i
    face = unit((vec(1) - vec(0)).cross(vec(2) - vec(0)))
    others = [unit((vec(b) - vec(a)).cross(vec(c) - vec(a))) if c in KINDS[kind] else None
              for a, b, c in neighbours]
    return face, others


def midedge_normals(kind):
    face, others = face_normals(kind)
    return [face if n is None else unit(face + n) for n in others]


@dataclass
class Jet:
    """A value with its gradient and upper-triangle Hessian over element dofs (sparse)."""

    value: sp.Expr
    grad: dict
    hess: dict


class Chain:
    """Stages of named intermediates: a chain rule written one small step at a time."""

    def __init__(self):
        self.groups: list[tuple] = []

    def name(self, prefix, expressions):
        out, group = [], []
        for k, e in enumerate(expressions):
            e = sp.sympify(e)
            if e.is_Number or e.is_Symbol:
                out.append(e)
                continue
            symbol = sp.Symbol(f"{prefix}_{k}", real=True)
            group.append((symbol, e))
            out.append(symbol)
        if group:
            self.groups.append(tuple(group))
        return out

    def compose(self, prefix, outer, placeholders, inner):
        """Jets of ``outer`` (expressions in ``placeholders``) at the jets ``inner``."""
        at = dict(zip(placeholders, (j.value for j in inner)))
        n = len(placeholders)
        values = self.name(f"{prefix}v", [f.xreplace(at) for f in outer])
        local = [[sp.diff(f, y) for y in placeholders] for f in outer]
        first = self.name(f"{prefix}d", [d.xreplace(at) for row in local for d in row])
        pairs = [(l, p) for l in range(n) for p in range(l, n)]
        second = self.name(f"{prefix}dd", [
            sp.diff(local[k][l], placeholders[p]).xreplace(at)
            for k in range(len(outer)) for l, p in pairs])
        dofs = sorted(set().union(*(j.grad for j in inner)))
        jets = []
        for k in range(len(outer)):
            d1 = first[k * n:(k + 1) * n]
            d2 = dict(zip(pairs, second[k * len(pairs):(k + 1) * len(pairs)]))

            def dd(l, p):
                return d2[(min(l, p), max(l, p))]

            grad = {i: sp.Add(*(d1[l] * inner[l].grad[i] for l in range(n) if i in inner[l].grad))
                    for i in dofs}
            # T[l][j] = sum_p d2f/dy_l dy_p dy_p/dx_j, then H_ij = sum_l dy_l/dx_i T[l][j].
            t_keys = [(l, j) for l in range(n) for j in dofs]
            t_values = self.name(f"{prefix}T{k}", [
                sp.Add(*(dd(l, p) * inner[p].grad[j] for p in range(n)
                         if j in inner[p].grad and dd(l, p) != 0)) for l, j in t_keys])
            t = dict(zip(t_keys, t_values))
            hess = {}
            for a, i in enumerate(dofs):
                for j in dofs[a:]:
                    hess[(i, j)] = sp.Add(
                        *(d1[l] * inner[l].hess[(i, j)] for l in range(n) if (i, j) in inner[l].hess),
                        *(inner[l].grad[i] * t[(l, j)] for l in range(n)
                          if i in inner[l].grad and t[(l, j)] != 0))
            grad_keys = [i for i in dofs if grad[i] != 0]
            grad_values = self.name(f"{prefix}g{k}", [grad[i] for i in grad_keys])
            hess_keys = [key for key in hess if hess[key] != 0]
            hess_values = self.name(f"{prefix}h{k}", [hess[key] for key in hess_keys])
            jets.append(Jet(values[k], dict(zip(grad_keys, grad_values)),
                            dict(zip(hess_keys, hess_values))))
        return jets


def _placeholders(prefix, count):
    return sp.symbols(f"{prefix}0:{count}", real=True)


def _unit_jets(chain, prefix, inner):
    y = sp.Matrix(_placeholders("y", 3))
    return chain.compose(prefix, list(unit(y)), list(y), inner)


def element_jets(kind):
    """(chain, energy jet, dof order) of one element kind."""
    slots = KINDS[kind]
    dofs = [(s, axis) for s in slots for axis in range(3)]
    index = {dof: i for i, dof in enumerate(dofs)}
    coordinate = {dof: Jet(COORDS[dof[0]][dof[1]], {index[dof]: sp.Integer(1)}, {})
                  for dof in dofs}
    chain = Chain()
    y = _placeholders("y", 9)
    a, b, c = sp.Matrix(y[0:3]), sp.Matrix(y[3:6]), sp.Matrix(y[6:9])
    cross = list((b - a).cross(c - a))

    def normal(prefix, triple):
        inner = [coordinate[(s, axis)] for s in triple for axis in range(3)]
        return _unit_jets(chain, f"{prefix}n", chain.compose(f"{prefix}u", cross, list(y), inner))

    face = normal("f", (0, 1, 2))
    neighbours = ((2, 1, 3), (0, 2, 4), (1, 0, 5))
    mids = []
    for i, triple in enumerate(neighbours):
        if triple[2] not in slots:
            mids.append(face)
            continue
        other = normal(f"o{i}", triple)
        s = sp.Matrix(_placeholders("y", 6))
        summed = chain.compose(f"s{i}", list(s[:3, 0] + s[3:, 0]), list(s), face + other)
        mids.append(_unit_jets(chain, f"m{i}", summed))
    y18 = _placeholders("y", 18)
    m = [sp.Matrix(y18[3 * i:3 * i + 3]) for i in range(3)]
    v = [sp.Matrix(y18[9 + 3 * i:12 + 3 * i]) for i in range(3)]
    inner = [j for jets in mids for j in jets] + [coordinate[(s, axis)] for s in (0, 1, 2)
                                                  for axis in range(3)]
    forms = chain.compose("F", list(fundamental_forms(m, v)), list(y18), inner)
    y6 = _placeholders("y", 6)
    (jet,) = chain.compose("E", [energy_of_forms(y6)], list(y6), forms)
    return chain, jet, len(dofs)


def _element_kernels(kind):
    slots = KINDS[kind]
    coords = tuple(s for slot in slots for s in COORDS[slot])
    args = coords + PARAMETERS
    chain, jet, n = element_jets(kind)
    pairs = [(i, j) for i in range(n) for j in range(i, n)]
    outputs = ([jet.value] + [jet.grad.get(i, sp.Integer(0)) for i in range(n)]
               + [jet.hess.get(p, sp.Integer(0)) for p in pairs])
    names = (("energy",) + tuple(f"g{i}" for i in range(n))
             + tuple(f"H{i}_{j}" for i, j in pairs))
    forms = fundamental_forms(midedge_normals(kind), [vec(s) for s in (0, 1, 2)])
    energy = energy_of_forms(forms)
    what = ("an interior face (six vertices: the face, then the three across its edges)"
            if kind == "interior" else
            "a face whose edge 0 (v1 v2) is on the plate's edge (five vertices: no v3)")
    return [
        Kernel(f"energy_{kind}", args, (energy,),
               f"Elastic energy (J) of {what}.", ("energy",), array=True),
        Kernel(f"element_{kind}", args, tuple(outputs),
               f"Energy (J), gradient ({n}) and row-major upper-triangle Hessian "
               f"({len(pairs)}) of {what}; dofs are the vertices' (x, y, z) in slot order.",
               names, tuple(chain.groups), array=True),
        Kernel(f"forms_{kind}", coords, forms,
               f"Discrete first and second fundamental forms (11, 12, 22) of {what}.",
               ("a11", "a12", "a22", "II11", "II12", "II22"), array=True),
    ]


def derive() -> Derivation:
    d = Derivation(name="shell", title="Discrete non-Euclidean shell: element energies, "
                   "gradients and Hessians")
    claims = d.claims
    e1, e2 = vec(1) - vec(0), vec(2) - vec(0)
    face = (e1).cross(e2)
    for i, (a, b, c) in enumerate(((2, 1, 3), (0, 2, 4), (1, 0, 5))):
        edge = vec(b) - vec(a)
        other = (vec(b) - vec(a)).cross(vec(c) - vec(a))
        claims.append(identity(
            f"shell.midedge_orthogonal.{i}", SECTION,
            f"the face normal and its neighbour's across edge {i} are both orthogonal to "
            "that edge, hence so is the mid-edge normal",
            sp.Matrix([sp.expand(face.dot(edge)), sp.expand(other.dot(edge))]),
            sp.zeros(2, 1)))
    # With m_i orthogonal to edge i, 2 (m1 - m0).e2 = 2 (m2 - m0).e1: II is symmetric.
    mv = [sp.Matrix(sp.symbols(f"m{i}x m{i}y m{i}z", real=True)) for i in range(3)]
    constraints = sp.solve([mv[0].dot(e2 - e1), mv[1].dot(e2), mv[2].dot(e1)],
                           [mv[0][0], mv[1][0], mv[2][0]], dict=True)[0]
    claims.append(identity(
        "shell.second_form_symmetric", SECTION,
        "(m1 - m0).e2 = (m2 - m0).e1 for mid-edge normals orthogonal to their edges: the "
        "discrete second fundamental form is symmetric",
        sp.cancel(((mv[1] - mv[0]).dot(e2) - (mv[2] - mv[0]).dot(e1)).subs(constraints)), 0))
    # A face of a flat plate at its reference shape has zero energy, and the reference face
    # from edge lengths is the law of cosines.
    abar_from_lengths = (L2**2, (L1**2 + L2**2 - L0**2) / 2, L1**2)
    flat = {COORDS[0][0]: 0, COORDS[0][1]: 0, COORDS[1][0]: L2, COORDS[1][1]: 0}
    cos0 = abar_from_lengths[1] / (L1 * L2)
    flat.update({COORDS[2][0]: L1 * cos0, COORDS[2][1]: L1 * sp.sqrt(1 - cos0**2)})
    flat.update({COORDS[v][2]: 0 for v in range(3)})
    claims.append(identity(
        "shell.reference_first_form", SECTION,
        "abar = [l2^2, (l1^2 + l2^2 - l0^2)/2, l1^2] is the first form of the flat triangle "
        "with edge lengths l0, l1, l2 (l_i opposite vertex i)",
        sp.Matrix([sp.simplify(e1.dot(e1).subs(flat)), sp.simplify(e1.dot(e2).subs(flat)),
                   sp.simplify(e2.dot(e2).subs(flat))]),
        sp.Matrix(abar_from_lengths)))
    # Why the non-Euclidean plate's Bonnet mode is an exact zero mode at any thickness: a
    # member of the family is a reference rotation of another. With a = exp(i alpha) and J
    # the rotation by alpha, b at Bonnet angle (n + 1) alpha is J^T b_0(a w) J; the metric
    # Omega(r)^2 (du^2 + dv^2) is rotation invariant, so X(theta) is congruent to X(0)
    # composed with the rotation w -> exp(i theta/(n+1)) w (fundamental theorem of surfaces).
    # An axisymmetric energy (delta = 0) is therefore the same on all of them, relaxed or
    # not; only the clamp (it holds material points) and the mesh's six-fold symmetry break it.
    q, p = energy.q, energy.p
    rotation = sp.Matrix([[(q + 1 / q) / 2, -(q - 1 / q) / (2 * sp.I)],
                          [(q - 1 / q) / (2 * sp.I), (q + 1 / q) / 2]])
    for order in energy.ORDERS:
        second_form, _, _ = energy.family_phase(order)
        rotated = rotation.T * second_form(sp.Integer(1)).subs(p, p * q) * rotation
        claims.append(identity(
            f"shell.family_is_rotation.n{order}", SECTION,
            f"n = {order}: b at Bonnet angle {order + 1} alpha equals the pullback of b at 0 "
            "under the reference rotation by alpha: with the axisymmetric metric, every member "
            "of the family is congruent to a rotation of the reference disk (the delta = 0 "
            "plate is degenerate along the family at any thickness; the clamp breaks it)",
            second_form(q ** (order + 1)), rotated.applyfunc(sp.cancel)))
    dims = {**dim.DIMENSIONS, **{str(s): dim.length for row in COORDS for s in row},
            **{str(s): dim.length**2 for s in ABAR + FORMS[:3]},
            **{str(s): dim.length for s in BBAR + FORMS[3:]}}
    forms = fundamental_forms(midedge_normals("interior"), [vec(s) for s in (0, 1, 2)])
    for i, name in enumerate(("a_11", "II_11")):
        claims.append(dim.check(f"shell.dimension.{name}", SECTION, f"discrete {name}",
                                forms[3 * i], dims[name], dims))
    claims.append(dim.check("shell.dimension.element_energy", SECTION, "element energy E(a, II)",
                            energy_of_forms(), dim.ENERGY, dims))
    area = sp.sqrt(sym2(ABAR).det()) / 2
    d.kernels.append(Kernel(
        "reference_face", (L0, L1, L2), abar_from_lengths + (area.subs(dict(zip(
            ABAR, abar_from_lengths))),),
        "Reference first form (11, 12, 22) and area of a face from its edge lengths "
        "(l_i opposite vertex i).", ("abar_11", "abar_12", "abar_22", "area"), array=True))
    for kind in KINDS:
        d.kernels += _element_kernels(kind)
    d.expressions.update(element_energy=energy_of_forms(), fundamental_forms=sp.Matrix(forms))
    return d
