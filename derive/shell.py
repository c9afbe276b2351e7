"""Discrete non-Euclidean shell: per-element energy, gradient and Hessian.

Paper: the plate energy the reduction starts from (see :mod:`energy`) on a triangulated
reference disk, for the normal-mode analysis the paper leaves to future work.

Discretization: discrete fundamental forms with mid-edge directors (Chen, Panetta,
Schneider, Zorin 2018; libshell's mid-edge-angle formulations, here with a unit director,
the DCS energy of Weischedel 2012). On a face (v0, v1, v2), counter-clockwise on the
reference disk, edge i is opposite vertex i, runs v(i+1) -> v(i+2), and v(3 + i) is the
vertex across it:

* first form ``a = [e1.e1, e1.e2, e2.e2]``, ``e1 = v1 - v0``, ``e2 = v2 - v0``;
* the director of edge i, a unit vector orthogonal to the edge:
  ``d_i = cos(phi_i) m_i + sin(phi_i) t_i x m_i`` with ``m_i = unit(n + n_i)`` the mid-edge
  average of the face normal and its neighbour's (``phi = 0`` is libshell's
  MidedgeAverage formulation), ``t_i`` the unit edge and ``phi_i`` the edge's own angle, a
  degree of freedom of the shell without mass. On a boundary edge ``m = n``; a free edge
  turns with its angle, a clamped edge's director is the clamp's (``d = free * (...) +
  (1 - free) * d_clamp`` with the parameter ``free`` 1 or 0);
* second form ``II = 2 [(d1 - d0).e1, (d1 - d0).e2, (d2 - d0).e2]``: the gradient of the
  mid-edge (Crouzeix–Raviart) interpolant of the director field, ``II = -dn . dX``;
* energy ``E = Abar [(h/8) A(a - abar, a - abar) + (h^3/24) A(II - bbar, II - bbar)]`` with
  ``Abar = sqrt(det abar)/2`` and the plate tensor of :mod:`energy` on ``abar``: the ESK
  density of the reduction, face by face, in the face's edge basis.

Why a director per edge: with the mid-edge average alone a boundary edge has no neighbour
(``m = n``, first order in the spacing: the free edge) and a clamp can hold positions but not
slopes. Linearized about a flat plate, this element is Morley's (vertex deflections and the
slope across each edge midpoint; II is the constant Hessian of the face's quadratic), whose
eigenvalues converge at second order in the spacing (Rannacher, Numer. Math. 33, 1979); the
free edge is a natural boundary condition, the clamp holds position and slope.

The reference forms ``abar`` (from the reference metric's edge lengths) and ``bbar``
(``delta`` times the discrete II of the preferred surface with its normals as directors)
are the runtime's inputs.

Gradient and Hessian: a symbolic second-order chain rule. The element energy is a short
dataflow of small steps (:func:`formulation`: cross product, unit vector, sum, differences,
director, forms, energy of the forms); each step is differentiated locally by SymPy and
composed with the jets of its inputs, and the steps are emitted as stages of one kernel
(derivatives of the composite are never expanded, which SymPy cannot do in reasonable time).
A step's composition costs as the square of its inputs, so linear combinations (the normals'
sum, the edges, the directors' changes) are steps of their own, before the nonlinear step
that takes them.

The mesh must resolve the bending of the curved plate: flat facets store membrane strain in
an isometric bending motion. :func:`locking_ratio` derives the ratio of that membrane energy
to the bending energy, ``s^4 kappa^2 / (12 h^2)`` for spacing s, curvature kappa, thickness
h: the facets are locking-free where ``s`` is small against ``(12 h^2/kappa^2)^(1/4)``,
the geometric mean of the thickness and the radius of curvature.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from . import dimensions as dim
from . import energy, magnet
from .energy import Y, delta, h, nu, plate_form
from .record import Derivation, Kernel, identity, paper_claim

SECTION = "shell"
SLOTS = 6  # the face's three vertices, then the three across its edges
COORDS = tuple(tuple(sp.Symbol(f"{axis}{v}", real=True) for axis in "xyz") for v in range(SLOTS))
ANGLES = sp.symbols("phi0 phi1 phi2", real=True)  # the edges' director angles (face's sense)
ABAR = sp.symbols("abar_11 abar_12 abar_22", real=True)
BBAR = sp.symbols("bbar_11 bbar_12 bbar_22", real=True)
CLAMP = sp.symbols("dx dy dz", real=True)  # a clamped boundary edge's director
FREE = sp.Symbol("free", real=True)  # 1: boundary edge 0 is free, 0: clamped
L0, L1, L2 = sp.symbols("l0 l1 l2", positive=True)  # reference lengths of the edges
TAU = sp.Symbol("tau", positive=True)  # shear viscosity of the Kelvin–Voigt solid (dynamics)
RATES = sp.symbols("a_11_dot a_12_dot a_22_dot II_11_dot II_12_dot II_22_dot", real=True)
VELOCITIES = tuple(tuple(sp.Symbol(f"{axis}{v}_dot", real=True) for axis in "xyz")
                   for v in range(SLOTS))
ANGLE_RATES = sp.symbols("phi0_dot phi1_dot phi2_dot", real=True)
BARYCENTRIC = sp.symbols("w0 w1 w2", real=True)  # the magnet's point in its face
ROTOR = sp.symbols("Sx Sy Sz", real=True)  # the rotor magnet's centre
HORIZONTAL = sp.symbols("ehx ehy ehz", real=True)  # e_h of derive/magnet.py
PARAMETERS = ABAR + BBAR + (h, Y, nu)
# Element kinds: which slots exist. "boundary": edge 0 (v1 v2) lies on the plate's edge.
KINDS = {"interior": (0, 1, 2, 3, 4, 5), "boundary": (0, 1, 2, 4, 5)}
# The neighbour across edge i, counter-clockwise: (v(i+2), v(i+1), v(3+i)), its edge reversed.
NEIGHBOURS = tuple(((i + 2) % 3, (i + 1) % 3, 3 + i) for i in range(3))
FORMS = sp.symbols("a_11 a_12 a_22 II_11 II_12 II_22", real=True)
# The first form of a flat triangle from its edge lengths (law of cosines; l_i opposite v_i).
REFERENCE_FIRST_FORM = (L2**2, (L1**2 + L2**2 - L0**2) / 2, L1**2)


def unit(v):
    return v / sp.sqrt(v.dot(v))


def sym2(components):
    a11, a12, a22 = components
    return sp.Matrix([[a11, a12], [a12, a22]])


def normal_of(a, b, c):
    """Unnormalized normal of the counter-clockwise triangle (a, b, c)."""
    return (b - a).cross(c - a)


def normal_sum(normal, other):
    """A face normal plus its neighbour's: the mid-edge average before it is normalized."""
    return normal + other


def midedge_average(normal, other):
    """The mid-edge average of a face normal and its neighbour's (libshell's MidedgeAverage)."""
    return unit(normal_sum(normal, other))


def director(angle, average, tangent):
    """The edge's director: its mid-edge average turned by ``angle`` about the edge."""
    return sp.cos(angle) * average + sp.sin(angle) * tangent.cross(average)


def boundary_director(angle, normal, tangent):
    """A boundary edge's director: the face normal turned about the edge (free), or the
    clamp's."""
    return FREE * director(angle, normal, tangent) + (1 - FREE) * sp.Matrix(CLAMP)


def differences(p0, p1, p2):
    """(p1 - p0, p2 - p0) stacked: the face's edge vectors, or its directors' changes."""
    return (p1 - p0).col_join(p2 - p0)


def forms_of_differences(edges, turns):
    """(a, II) components (11, 12, 22) from the stacked edges (e1, e2) and director changes
    (d1 - d0, d2 - d0)."""
    e1, e2, t1, t2 = edges[:3, 0], edges[3:, 0], turns[:3, 0], turns[3:, 0]
    return sp.Matrix([e1.dot(e1), e1.dot(e2), e2.dot(e2),
                      2 * t1.dot(e1), 2 * t1.dot(e2), 2 * t2.dot(e2)])


def energy_of_forms(forms):
    """E = Abar [(h/8) A(a - abar) + (h^3/24) A(II - bbar)] of one face."""
    abar = sym2(ABAR)
    inverse = abar.adjugate() / abar.det()
    area = sp.sqrt(abar.det()) / 2
    stretching = h / 8 * plate_form(sym2(forms[:3]) - abar, inverse)
    bending = h**3 / 24 * plate_form(sym2(forms[3:]) - sym2(BBAR), inverse)
    return sp.Matrix([area * (stretching + bending)])


def formulation(kind, leaf, step, *, with_energy=True):
    """The element's (forms, energy) as a dataflow of small steps.

    ``leaf(symbols)`` makes an input vector, ``step(name, function, inputs)`` applies a
    function of column vectors to input nodes: plain expressions, or jets (:class:`Chain`).
    """
    x = [leaf(COORDS[s]) if s in KINDS[kind] else None for s in range(SLOTS)]
    phi = [leaf((angle,)) for angle in ANGLES]

    def normal(tag, a, b, c):
        return step(f"{tag}n", unit, [step(f"{tag}u", normal_of, [x[a], x[b], x[c]])])

    face = normal("f", 0, 1, 2)
    directors = []
    for i, (a, b, c) in enumerate(NEIGHBOURS):
        tangent = step(f"t{i}", lambda p, q: unit(q - p), [x[b], x[a]])
        if x[c] is None:
            directors.append(step(f"d{i}", boundary_director, [phi[i], face, tangent]))
            continue
        # midedge_average as two steps: the unit vector then has three inputs, not six (a
        # fifth fewer operations in the interior element's Hessian)
        pair = step(f"s{i}", normal_sum, [face, normal(f"o{i}", a, b, c)])
        average = step(f"m{i}", unit, [pair])
        directors.append(step(f"d{i}", director, [phi[i], average, tangent]))
    # the forms from the differences: 12 inputs, not the directors' and vertices' 18
    forms = step("F", forms_of_differences,
                 [step("e", differences, x[:3]), step("g", differences, directors)])
    return forms, (step("E", energy_of_forms, [forms]) if with_energy else None)


def _vectors(inputs):
    return [v[0] if len(v) == 1 else sp.Matrix(v) for v in inputs]


def expressions(kind):
    """(forms, energy) of an element kind as plain SymPy expressions."""
    def step(_name, function, inputs):
        return list(function(*_vectors(inputs)))

    return formulation(kind, list, step)


def staged(kind):
    """(chain, forms, energy) of an element kind, every step's values named: small stages."""
    chain = Chain()

    def step(name, function, inputs):
        return chain.name(f"{name}v", list(function(*_vectors(inputs))))

    forms, energy_ = formulation(kind, list, step)
    return chain, forms, energy_


@dataclass
class Jet:
    """A value with its gradient and upper-triangle Hessian over element dofs (sparse)."""

    value: sp.Expr
    grad: dict
    hess: dict


class Chain:
    """Stages of named intermediates: a chain rule written one small step at a time
    (``order=1``: gradients only)."""

    def __init__(self, order: int = 2):
        self.groups: list[tuple] = []
        self.order = order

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
        dofs = sorted(set().union(*(j.grad for j in inner)))
        if self.order == 1:
            return [self._first(prefix, k, values[k], first[k * n:(k + 1) * n], inner, dofs)
                    for k in range(len(outer))]
        pairs = [(l, p) for l in range(n) for p in range(l, n)]
        second = self.name(f"{prefix}dd", [
            sp.diff(local[k][l], placeholders[p]).xreplace(at)
            for k in range(len(outer)) for l, p in pairs])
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

    def _first(self, prefix, k, value, d1, inner, dofs):
        grad = {i: sp.Add(*(d1[l] * inner[l].grad[i] for l in range(len(inner))
                            if i in inner[l].grad)) for i in dofs}
        keys = [i for i in dofs if grad[i] != 0]
        return Jet(value, dict(zip(keys, self.name(f"{prefix}g{k}", [grad[i] for i in keys]))), {})

    def step(self, name, function, inputs):
        """Jets of ``function`` (of column vectors) at input nodes (lists of jets)."""
        sizes = [len(v) for v in inputs]
        y = sp.symbols(f"y0:{sum(sizes)}", real=True)
        vectors, start = [], 0
        for size in sizes:
            vectors.append(y[start] if size == 1 else sp.Matrix(y[start:start + size]))
            start += size
        outer = list(function(*vectors))
        return self.compose(name, outer, list(y), [j for v in inputs for j in v])


def element_jets(kind):
    """(chain, energy jet, number of dofs) of one element kind. Dofs: the vertices' (x, y, z)
    in slot order, then the three director angles."""
    chain = Chain()
    symbols = [s for slot in KINDS[kind] for s in COORDS[slot]] + list(ANGLES)
    index = {s: i for i, s in enumerate(symbols)}

    def leaf(components):
        return [Jet(s, {index[s]: sp.Integer(1)}, {}) for s in components]

    _, (jet,) = formulation(kind, leaf, chain.step)
    return chain, jet, len(symbols)


def element_args(kind):
    extra = CLAMP + (FREE,) if kind == "boundary" else ()
    return (tuple(s for slot in KINDS[kind] for s in COORDS[slot]) + ANGLES, PARAMETERS + extra)


def _element_kernels(kind):
    dofs, parameters = element_args(kind)
    chain, jet, n = element_jets(kind)
    pairs = [(i, j) for i in range(n) for j in range(i, n)]
    outputs = ([jet.value] + [jet.grad.get(i, sp.Integer(0)) for i in range(n)]
               + [jet.hess.get(p, sp.Integer(0)) for p in pairs])
    names = (("energy",) + tuple(f"g{i}" for i in range(n))
             + tuple(f"H{i}_{j}" for i, j in pairs))
    values, forms, (element_energy,) = staged(kind)
    what = ("an interior face (six vertices: the face, then the three across its edges; "
            "the three edges' director angles)"
            if kind == "interior" else
            "a face whose edge 0 (v1 v2) is on the plate's edge (five vertices: no v3; the "
            "three edges' director angles; edge 0 free (free = 1) or clamped to the director "
            "(dx, dy, dz) (free = 0))")
    form_args = dofs + (CLAMP + (FREE,) if kind == "boundary" else ())
    return [
        Kernel(f"energy_{kind}", dofs + parameters, (element_energy,),
               f"Elastic energy (J) of {what}.", ("energy",), tuple(values.groups), array=True),
        Kernel(f"element_{kind}", dofs + parameters, tuple(outputs),
               f"Energy (J), gradient ({n}) and row-major upper-triangle Hessian "
               f"({len(pairs)}) of {what}; dofs are the vertices' (x, y, z) in slot order, "
               "then phi0, phi1, phi2.", names, tuple(chain.groups), array=True),
        Kernel(f"forms_{kind}", form_args, tuple(forms),
               f"Discrete first and second fundamental forms (11, 12, 22) of {what}.",
               ("a11", "a12", "a22", "II11", "II12", "II22"), tuple(values.groups[:-1]), array=True),
    ]


def _director_angle_kernels():
    """The angle that turns an edge's mid-edge average (interior) or face normal (boundary)
    into a given direction N, projected orthogonal to the edge: the directors of a smooth
    surface sampled at the edge midpoints."""
    v = [sp.Matrix(COORDS[s]) for s in range(4)]
    target = sp.Matrix(sp.symbols("Nx Ny Nz", real=True))
    tangent = unit(v[2] - v[1])
    face = unit(normal_of(v[0], v[1], v[2]))
    kernels = []
    neighbour = unit(normal_of(*(v[s] for s in NEIGHBOURS[0])))
    for kind, average in (("interior", midedge_average(face, neighbour)), ("boundary", face)):
        angle = sp.atan2(target.dot(tangent.cross(average)), target.dot(average))
        args = tuple(s for slot in range(4 if kind == "interior" else 3) for s in COORDS[slot])
        kernels.append(Kernel(
            f"director_angle_{kind}", args + tuple(target), (angle,),
            f"Director angle phi of edge 0 (v1 -> v2) of the face (v0, v1, v2)"
            f"{' with v3 across it' if kind == 'interior' else ' (a boundary edge)'} that "
            "points its director along N projected orthogonal to the edge.", ("phi",), array=True))
    return kernels


def _membrane_kernel():
    """Stretching part of a mode's stiffness: Abar (h/4) A(a', a'), a' = da/dt along u."""
    v = [sp.Matrix(COORDS[s]) for s in range(3)]
    u = [sp.Matrix(sp.symbols(f"u{s} v{s} w{s}", real=True)) for s in range(3)]
    t = sp.Symbol("t", real=True)
    moved = [vi + t * ui for vi, ui in zip(v, u)]
    e1, e2 = moved[1] - moved[0], moved[2] - moved[0]
    rate = [sp.expand(sp.diff(f, t).subs(t, 0)) for f in (e1.dot(e1), e1.dot(e2), e2.dot(e2))]
    abar = sym2(ABAR)
    value = sp.sqrt(abar.det()) / 2 * h / 4 * plate_form(sym2(rate), abar.adjugate() / abar.det())
    args = tuple(s for slot in range(3) for s in COORDS[slot]) + tuple(
        s for ui in u for s in ui) + ABAR + (h, Y, nu)
    return Kernel("membrane_stiffness", args, (value,),
                  "Stretching part of the stiffness u.K.u of a face displaced along u (the "
                  "second derivative of its stretching energy without prestress, J per "
                  "unit u squared): Abar (h/4) A(a', a'), a' = da/dt.", ("membrane",), array=True)


def dissipation_of_rates(rates):
    """The Rayleigh function D = (1/2) int eps_dot : V : eps_dot dV of one face from the rates
    of its forms, through the thickness like the energy: Abar [(h/8) A_V(a') + (h^3/24) A_V(II')].

    V is the viscosity of :mod:`dynamics`' Kelvin–Voigt solid: shear viscosity tau (the
    pendulum's beta), and a bulk viscosity the pendulum does not see (its rates are
    traceless) fixed here by one retardation time, V = (tau/mu) C: A_V is the plate tensor
    with Y -> 2 (1 + nu) tau, so (1/2) A_V(e, e) = tau e:e for a traceless rate e."""
    abar = sym2(ABAR)
    inverse = abar.adjugate() / abar.det()
    area = sp.sqrt(abar.det()) / 2

    def viscous(rate):
        return plate_form(rate, inverse).xreplace({Y: 2 * (1 + nu) * TAU})

    return sp.Matrix([area * (h / 8 * viscous(sym2(rates[:3]))
                              + h**3 / 24 * viscous(sym2(rates[3:])))])


def _forms_jacobian(kind):
    """(chain, forms' jets, Jacobian J (6 x n), velocities, rates J u, the viscous stress
    W J u with W the Hessian of D in the rates, D at J u) of an element kind: a first-order
    chain."""
    dofs, _ = element_args(kind)
    velocities = tuple(s for slot in KINDS[kind] for s in VELOCITIES[slot]) + ANGLE_RATES
    chain = Chain(order=1)
    index = {s: i for i, s in enumerate(dofs)}

    def leaf(components):
        return [Jet(s, {index[s]: sp.Integer(1)}, {}) for s in components]

    forms, _ = formulation(kind, leaf, chain.step, with_energy=False)
    n = len(dofs)
    jacobian = [[f.grad.get(i, sp.Integer(0)) for i in range(n)] for f in forms]
    rates = chain.name("R", [sp.Add(*(row[i] * velocities[i] for i in range(n)))
                             for row in jacobian])
    (d,) = dissipation_of_rates(RATES)
    w = sp.hessian(d, RATES)
    stress = chain.name("S", [sum(w[k, l] * rates[l] for l in range(6)) for k in range(6)])
    return chain, forms, jacobian, velocities, w, stress, d.xreplace(dict(zip(RATES, rates)))


def _dissipation_kernel(kind):
    """D, its velocity gradient C u and the damping matrix C = J^T W J of an element, with J
    the Jacobian of the forms (a first-order chain) and W the Hessian of D in the rates."""
    dofs, parameters = element_args(kind)
    chain, _, jacobian, velocities, w, stress, value = _forms_jacobian(kind)
    n = len(dofs)
    grad = [sp.Add(*(jacobian[k][i] * stress[k] for k in range(6))) for i in range(n)]
    wj = chain.name("WJ", [sp.Add(*(w[k, l] * jacobian[l][j] for l in range(6)))
                           for k in range(6) for j in range(n)])
    pairs = [(i, j) for i in range(n) for j in range(i, n)]
    damping = [sp.Add(*(jacobian[k][i] * wj[k * n + j] for k in range(6))) for i, j in pairs]
    return Kernel(
        f"dissipation_{kind}", dofs + velocities + parameters + (TAU,),
        (value, *grad, *damping),
        f"Rayleigh function D (W) of the {kind} element at the dof rates (x, y, z rates of the "
        f"vertices in slot order, then phi0, phi1, phi2 rates), its velocity gradient ({n}, "
        f"C u) and the row-major upper triangle ({len(pairs)}) of the damping matrix C "
        "(D = u.C.u/2, Kelvin–Voigt with V = (tau/mu) C).",
        ("D",) + tuple(f"g{i}" for i in range(n)) + tuple(f"C{i}_{j}" for i, j in pairs),
        tuple(chain.groups), array=True)


def _force_kernel(kind):
    """The forces a Newton iteration of the dynamics needs, without the matrices: the elastic
    gradient J^T dE/dF and the viscous one C u = J^T W J u of an element, both through the
    forms' Jacobian J (a first-order chain: E and D are functions of the forms)."""
    dofs, parameters = element_args(kind)
    chain, forms, jacobian, velocities, _, stress, _ = _forms_jacobian(kind)
    n = len(dofs)
    (element_energy,) = energy_of_forms(FORMS)
    at = dict(zip(FORMS, (f.value for f in forms)))
    elastic = chain.name("P", [sp.diff(element_energy, f).xreplace(at) for f in FORMS])
    grad = [sp.Add(*(jacobian[k][i] * elastic[k] for k in range(6))) for i in range(n)]
    viscous = [sp.Add(*(jacobian[k][i] * stress[k] for k in range(6))) for i in range(n)]
    return Kernel(
        f"force_{kind}", dofs + velocities + parameters + (TAU,), (*grad, *viscous),
        f"Elastic gradient ({n}) and viscous force C u ({n}) of the {kind} element (dofs "
        f"and their rates as in dissipation_{kind}): what element_{kind} and "
        f"dissipation_{kind} give, without their matrices.",
        tuple(f"g{i}" for i in range(n)) + tuple(f"Cu{i}" for i in range(n)),
        tuple(chain.groups), array=True)


def _dipole_kernel():
    """The energy of derive/magnet.py's point dipoles with the sheet magnet rigidly attached
    to a face: at the point with barycentric weights w of its vertices, its moment along
    the face's unit normal; the rotor's centre and e_h (from magnet_pose) are inputs."""
    chain = Chain()
    dofs = tuple(s for slot in range(3) for s in COORDS[slot])
    index = {s: i for i, s in enumerate(dofs)}
    x = [[Jet(s, {index[s]: sp.Integer(1)}, {}) for s in COORDS[v]] for v in range(3)]
    normal = chain.step("fn", unit, [chain.step("fu", normal_of, x)])
    position = chain.step("P", lambda a, b, c: sum((w * v for w, v in zip(BARYCENTRIC, (a, b, c))),
                                                    sp.zeros(3, 1)), x)
    e_h, e_z = sp.Matrix(HORIZONTAL), sp.Matrix([0, 0, 1])
    e_t = e_z.cross(e_h)
    a_h, a_t, a_z, b_h, b_t, b_z = magnet.PLANE
    wt = 2 * sp.pi * magnet.f * magnet.t
    rotor = magnet.m2 * (sp.cos(wt) * (a_h * e_h + a_t * e_t + a_z * e_z)
                         + sp.sin(wt) * (b_h * e_h + b_t * e_t + b_z * e_z))
    (jet,) = chain.step("U", lambda n_, p_: sp.Matrix([magnet.dipole_energy(
        magnet.m1 * n_, rotor, sp.Matrix(ROTOR) - p_, magnet.mu0)]), [normal, position])
    pairs = [(i, j) for i in range(9) for j in range(i, 9)]
    parameters = (BARYCENTRIC + ROTOR + HORIZONTAL
                  + (magnet.t, magnet.f, magnet.m1, magnet.m2, magnet.mu0) + magnet.PLANE)
    return Kernel(
        "dipole_face", dofs + parameters,
        (jet.value, *(jet.grad.get(i, sp.Integer(0)) for i in range(9)),
         *(jet.hess.get(p, sp.Integer(0)) for p in pairs)),
        "Point-dipole energy U (J) of the sheet magnet on the face (v0, v1, v2) (at the "
        "barycentric point w, moment m1 along the face's unit normal) in the field of the "
        "rotor (centre S, moment m2 (cos(2 pi f t) a + sin(2 pi f t) b) in the frame "
        "(e_h, z x e_h, z)), its gradient (9) and upper-triangle Hessian (45) in the "
        "vertices' (x, y, z).",
        ("U",) + tuple(f"g{i}" for i in range(9)) + tuple(f"H{i}_{j}" for i, j in pairs),
        tuple(chain.groups), array=True)


def locking_ratio():
    """Membrane over bending energy of a flat-faceted isometric bending motion.

    An edge of length s follows the surface as a chord of an arc of curvature kappa; when an
    isometric motion changes kappa by dk (arc length fixed), the chord's length changes by
    the strain eps = s^2 kappa dk/12 + O(s^4) that flat facets have to take as stretching.
    Against the bending energy of dk (same plate tensor, uniaxial), with the ESK weights
    (h/8) A(a - abar) (a - abar = 2 eps) and (h^3/24) A(II - bbar).
    """
    s, kappa, dk = sp.symbols("s kappa dk", positive=True)
    chord = 2 / kappa * sp.sin(s * kappa / 2)  # s is the arc length here
    strain = sp.series(sp.diff(chord / s, kappa), s, 0, 3).removeO() * dk
    one = sp.eye(2)
    uniaxial = sp.Matrix([[1, 0], [0, 0]])
    membrane = h / 8 * plate_form(2 * strain * uniaxial, one)
    bending = h**3 / 24 * plate_form(dk * uniaxial, one)
    return s, kappa, sp.simplify(membrane / bending), strain


def _claims(d, forms):
    claims = d.claims
    v = [sp.Matrix(COORDS[s]) for s in range(SLOTS)]
    face = normal_of(v[0], v[1], v[2])
    for i, (a, b, c) in enumerate(NEIGHBOURS):
        edge = v[a] - v[b]
        other = normal_of(v[a], v[b], v[c])
        claims.append(identity(
            f"shell.director_orthogonal.{i}", SECTION,
            f"the face normal, its neighbour's across edge {i} and the edge times their sum "
            "are orthogonal to that edge, hence so is the director at any angle",
            sp.Matrix([sp.expand(face.dot(edge)), sp.expand(other.dot(edge)),
                       sp.expand(edge.cross(face + other).dot(edge))]),
            sp.zeros(3, 1)))
    # With d_i orthogonal to edge i, 2 (d1 - d0).e2 = 2 (d2 - d0).e1: II is symmetric.
    e1, e2 = v[1] - v[0], v[2] - v[0]
    mv = [sp.Matrix(sp.symbols(f"m{i}x m{i}y m{i}z", real=True)) for i in range(3)]
    constraints = sp.solve([mv[0].dot(e2 - e1), mv[1].dot(e2), mv[2].dot(e1)],
                           [mv[0][0], mv[1][0], mv[2][0]], dict=True)[0]
    claims.append(identity(
        "shell.second_form_symmetric", SECTION,
        "(d1 - d0).e2 = (d2 - d0).e1 for directors orthogonal to their edges: the "
        "discrete second fundamental form is symmetric",
        sp.cancel(((mv[1] - mv[0]).dot(e2) - (mv[2] - mv[0]).dot(e1)).subs(constraints)), 0))
    # The director angle kernel inverts the director: in a frame with average = z and
    # edge = x (the formula uses only dot products), d(phi(N)) = N projected, normalized.
    target = sp.Matrix(sp.symbols("Nx Ny Nz", real=True))
    z, x_axis = sp.Matrix([0, 0, 1]), sp.Matrix([1, 0, 0])
    angle = sp.atan2(target.dot(x_axis.cross(z)), target.dot(z))
    projected = sp.Matrix([0, target[1], target[2]])
    claims.append(identity(
        "shell.director_angle_inverts", SECTION,
        "the director at the angle atan2(N.(t x m), N.m) is N projected orthogonal to the "
        "edge, normalized: a smooth surface's normals are directors of the discrete one",
        director(angle, z, x_axis), projected / sp.sqrt(projected.dot(projected))))
    # The reference face from edge lengths is the law of cosines.
    flat = {COORDS[0][0]: 0, COORDS[0][1]: 0, COORDS[1][0]: L2, COORDS[1][1]: 0}
    cos0 = REFERENCE_FIRST_FORM[1] / (L1 * L2)
    flat.update({COORDS[2][0]: L1 * cos0, COORDS[2][1]: L1 * sp.sqrt(1 - cos0**2)})
    flat.update({COORDS[s][2]: 0 for s in range(3)})
    claims.append(identity(
        "shell.reference_first_form", SECTION,
        "abar = [l2^2, (l1^2 + l2^2 - l0^2)/2, l1^2] is the first form of the flat triangle "
        "with edge lengths l0, l1, l2 (l_i opposite vertex i)",
        sp.Matrix([sp.simplify(forms[k].subs(flat)) for k in range(3)]),
        sp.Matrix(REFERENCE_FIRST_FORM)))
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
    ad, bd = sp.symbols("a_dot b_dot", real=True)
    traceless = sp.Matrix([[ad, bd], [bd, -ad]])
    claims.append(identity(
        "shell.viscous_tensor", SECTION,
        "(1/2) A_V(e, e) = tau e:e for a traceless rate e (orthonormal frame): the shell's "
        "dissipation has the density of the pendulum's Rayleigh function (dynamics)",
        sp.expand(plate_form(traceless, sp.eye(2)).xreplace({Y: 2 * (1 + nu) * TAU}) / 2),
        TAU * (2 * ad**2 + 2 * bd**2)))
    s, kappa, ratio, strain = locking_ratio()
    dk = sp.Symbol("dk", positive=True)
    claims.append(identity(
        "shell.chord_strain", SECTION,
        "a chord over an arc of length s and curvature kappa shortens by the strain "
        "s^2 kappa dk/12 when kappa grows by dk (the stretching flat facets take in an "
        "isometric bending motion)", strain, -s**2 * kappa * dk / 12))
    claims.append(identity(
        "shell.locking_ratio", SECTION,
        "membrane over bending energy of that strain in the ESK energy: s^4 kappa^2/(12 h^2) "
        "(the mesh resolves the bending where this is small; for the aged plate's Bonnet "
        "motion, whose stiffness is delta times the shell's, divided by delta)",
        ratio, s**4 * kappa**2 / (12 * h**2)))
    dims = {**dim.DIMENSIONS, **{str(c): dim.length for row in COORDS for c in row},
            **{str(c): dim.length**2 for c in ABAR + FORMS[:3]},
            **{str(c): dim.length for c in BBAR + FORMS[3:]},
            **{str(c): dim.DIMENSIONLESS for c in ANGLES + CLAMP + (FREE,)},
            "s": dim.length, "kappa": 1 / dim.length}
    for i, name in enumerate(("a_11", "II_11")):
        claims.append(dim.check(f"shell.dimension.{name}", SECTION, f"discrete {name}",
                                forms[3 * i], dims[name], dims))
    claims.append(dim.check("shell.dimension.element_energy", SECTION, "element energy E(a, II)",
                            energy_of_forms(FORMS)[0], dim.ENERGY, dims))
    claims.append(dim.check("shell.dimension.locking_ratio", SECTION, "locking ratio",
                            ratio, dim.DIMENSIONLESS, dims))
    return ratio, s, kappa


# The model's verdicts on the paper's statements about the modes, measured with the runtime
# (`modes.convergence(Sheet(), [20, 40, 80])`, benchmarks/shell-refinement.csv; Richardson
# extrapolation of order 2 from 40 and 80 rings, observed orders 1.97-2.00; the clamp scan
# of notebook 06 at 20 rings): quoted here, since a derivation does not run the shell.
SPECTRUM_HZ = {"Bonnet": 6.0639, "tilt about the mount": 6.5811, "twist about the mount": 7.8294,
               "m=0 bending": 10.2270, "flapping": 55.1343}
REDUCED_F0_HZ = 6.0003

# The reduction tested in time (issue 14 part 2), measured with the runtime: the Bonnet
# mode's frequency and its Kelvin–Voigt t_relax = I/beta (shell_dynamics.modal_relaxation,
# the derived damping matrix) at 5/10/20/40 rings, observed orders 1.68/1.88 (f) and
# 1.81/1.93 (t_relax), extrapolated at order 2 from 20 and 40 rings; the free release from
# theta0 = 0.3 (shell_dynamics.free_release, 5 rings, dt = 1 ms, 0.6 s: 5.7829 Hz,
# 0.18662 s) agrees with the 5-ring modal values to 1e-4 and 3e-4. In time at 10 rings
# (free_release, dt = 1 ms, the pendulum fitted over 0.6 s; dt = 0.5 ms moves them by
# 4e-4 and 2e-4 at most): theta0 -> (f0 Hz, t_relax s).
RELEASE_RINGS = (5, 10, 20, 40)
RELEASE_F_HZ = (5.7834, 5.9803, 6.0416, 6.0582)
RELEASE_T_RELAX_S = (0.18668, 0.17678, 0.17396, 0.17322)
RELEASE_EXTRAPOLATED = (6.0638, 0.17297)  # Hz, s
REDUCED_T_RELAX_S = 0.16695
# (From 0.3 this quoted 5.9773 Hz and 0.17666 s until 2026-12-24: the fit to the run's first
# 0.178 s, where a 4e-15 s step to a save time stopped Newton, unreported.)
RELEASE_IN_TIME = {"0.3": (5.9790, 0.17675), "pi/2": (5.9628, 0.17616)}  # 10 rings


def _reduction(claims):
    f, t = RELEASE_EXTRAPOLATED
    table = "; ".join(f"{n} rings {a:.4f} Hz, {b:.5f} s" for n, a, b in
                      zip(RELEASE_RINGS, RELEASE_F_HZ, RELEASE_T_RELAX_S))
    (f_small, t_small), (f_large, t_large) = RELEASE_IN_TIME["0.3"], RELEASE_IN_TIME["pi/2"]
    f_mode, t_mode = RELEASE_F_HZ[1], RELEASE_T_RELAX_S[1]
    claims.append(paper_claim(
        "shell.reduction.frequency", SECTION,
        "the shell's Bonnet angle oscillates at the reduced pendulum's f0 to 2 % "
        "(paper-free-aged, clamped at 3 mm; 1 = yes)",
        sp.Integer(1), sp.Integer(int(abs(f / REDUCED_F0_HZ - 1) < 0.02)),
        because=f"model's verdict: {f:.4f} Hz extrapolated in the mesh against "
        f"{REDUCED_F0_HZ} Hz (+{100 * (f / REDUCED_F0_HZ - 1):.2f} %: the clamp, which holds "
        f"the slope the Bonnet motion turns); {table}. In time (the nonlinear shell released "
        f"at 10 rings, dt 1 ms): from 0.3 {f_small:.4f} Hz, from pi/2 {f_large:.4f} Hz "
        f"({100 * (f_large / f_mode - 1):+.2f} % from the mode's {f_mode:.4f} Hz: the shell's "
        "amplitude dependence beyond the pendulum's sin theta, -0.24 % at 5 rings and -0.30 % "
        "at 20; not the step's, dt 0.25 ms moves it by 3e-4)",
        paper_text="I theta'' + 2 beta theta' + k sin(theta) = 0, f0 ~ 6 Hz"))
    claims.append(paper_claim(
        "shell.reduction.relaxation", SECTION,
        "the shell's Bonnet angle relaxes in the reduced pendulum's t_relax = I/beta to 5 % "
        "(Kelvin–Voigt damping of the same dissipation potential; 1 = yes)",
        sp.Integer(1), sp.Integer(int(abs(t / REDUCED_T_RELAX_S - 1) < 0.05)),
        because=f"model's verdict: {t:.5f} s extrapolated against {REDUCED_T_RELAX_S} s "
        f"(+{100 * (t / REDUCED_T_RELAX_S - 1):.1f} %): at 20 rings the mode's inertia is the "
        "family's (+0.07 %) but its dissipation is 3.6 % below the family's (dX/dtheta), "
        "which equals beta over the annulus to 5.6e-4: the clamp holds the plate near the "
        "mount, where -K, the dissipation density, is largest. In time (10 rings, dt 1 ms): "
        f"from 0.3 {t_small:.5f} s, from pi/2 {t_large:.5f} s against the mode's "
        f"{t_mode:.5f} s ({100 * (t_large / t_mode - 1):+.2f} %): the release from the "
        "paper's pi/2 relaxes as the linear mode of the same mesh",
        paper_text="t_relax = I/beta ~ 1/6 s"))


def _verdicts(claims):
    ranked = sorted(SPECTRUM_HZ, key=SPECTRUM_HZ.get)
    listing = ", ".join(f"{label} {f:.4f} Hz" for label, f in SPECTRUM_HZ.items())
    claims.append(paper_claim(
        "shell.zero_mode_softest", SECTION,
        "the aged sheet's softest normal mode is the Bonnet (zero) mode: its rank in the "
        "second-order shell's spectrum (paper-free-aged, clamped at our 3 mm estimate)",
        sp.Integer(1), sp.Integer(ranked.index("Bonnet") + 1),
        because=f"model's verdict (extrapolated in the mesh): {listing}; reduced f0 = "
        f"{REDUCED_F0_HZ} Hz. The next modes are the plate wobbling on its mount, which only "
        "the clamp resists: at a clamp radius of 2 mm or less (reference disk) the twist and "
        "the tilts fall below the Bonnet mode, at 2.5 mm and more they stay above it",
        paper_text="Despite developing a preferred configuration, the zero mode remains the "
        "softest mode (rank 1)"))
    claims.append(paper_claim(
        "shell.flapping_frequency", SECTION,
        "the flapping mode (principal axes fixed, the lobes modulated) is reached by the drive "
        "of the experiments, 1-6 Hz (paper: it emerged at high applied frequencies)",
        sp.Integer(6), sp.Float(SPECTRUM_HZ["flapping"], 6), expect="differs",
        because=f"the shell's flapping mode is at {SPECTRUM_HZ['flapping']} Hz = "
        f"{SPECTRUM_HZ['flapping'] / REDUCED_F0_HZ:.2f} f0, a membrane mode (99 % of its "
        "stiffness is stretching: growing lobes at a fixed metric stretch), nearly "
        "independent of the aging and the thickness: neither its resonance nor the 2:1 "
        "parametric one is in the drive's range, so the paper's flapping is not its linear "
        "resonance (with our Y = 1 MPa estimate; the modulus would have to be ~80 times "
        "smaller); the nonlinear coupling the paper points to is left to the shell dynamics",
        paper_text="drive frequency reaching flapping <= 6 Hz"))


def derive() -> Derivation:
    d = Derivation(name="shell", title="Discrete non-Euclidean shell: element energies, "
                   "gradients and Hessians")
    forms, _ = expressions("interior")
    ratio, s, kappa = _claims(d, forms)
    _verdicts(d.claims)
    _reduction(d.claims)
    _driven(d.claims)
    area = sp.sqrt(sym2(REFERENCE_FIRST_FORM).det()) / 2
    d.kernels.append(Kernel(
        "reference_face", (L0, L1, L2), REFERENCE_FIRST_FORM + (area,),
        "Reference first form (11, 12, 22) and area of a face from its edge lengths "
        "(l_i opposite vertex i).", ("abar_11", "abar_12", "abar_22", "area"), array=True))
    for kind in KINDS:
        d.kernels += _element_kernels(kind)
    d.kernels += _director_angle_kernels()
    d.kernels.append(_membrane_kernel())
    d.kernels += [_dissipation_kernel(kind) for kind in KINDS] + [_dipole_kernel()]
    d.kernels += [_force_kernel(kind) for kind in KINDS]
    d.kernels.append(Kernel(
        "locking_ratio", (s, h, kappa, delta), (ratio / delta,),
        "Membrane over bending stiffness of the aged plate's Bonnet motion on flat facets of "
        "spacing s (thickness h, curvature kappa, aging delta): the mesh resolves the bending "
        "where it is small.", ("ratio",), array=True))
    d.expressions.update(element_energy=energy_of_forms(FORMS)[0], fundamental_forms=forms)
    return d


# The reduction under the drive (issue 14, studies (2) and (3)), measured with the runtime
# (`python -m enneper_sym.shell_study CASE`, benchmarks/shell-study.csv, 5 rings unless
# stated; `shell_study.quality` for the modes' damping): quoted here.
# Flapping mode: (rings, f Hz, Kelvin–Voigt t_relax s, Q = pi f t_relax).
FLAPPING_QUALITY = ((5, 86.4641, 0.0018083, 0.4912), (10, 55.2416, 0.0046212, 0.8020),
                    (20, 55.1608, 0.0046348, 0.8032))
BONNET_QUALITY_20 = 3.302  # the Bonnet mode's Q at 20 rings, for comparison
# flap-x1-5: paper-spinning's magnets (d = 5 cm) turning at the 5-ring mesh's flapping
# frequency, 1.5 s at dt = 0.5 ms: (pendulum max |theta| rad, shell mean theta over the
# last second rad, shell's late flapping amplitude mm, max residual mm, crossings).
FLAP_DRIVE_5 = (86.4641, 0.0898, 0.44, 0.33, 7.1, 0)
# The paper's driven scenes (study 2) and its 1-6 Hz at a small rotor distance (study 3),
# dt 2 ms, 6 s (10 s for spinning-5): case -> (f Hz, d m, pendulum regime, pendulum max
# |theta| rad, shell regime, shell max |theta| rad, shell max non-isometric residual m,
# shell's flapping amplitude over the last fifth m), as benchmarks/shell-study.csv has them.
DRIVEN = {
    "bounded-5": (1.0, 0.07, "bounded", 0.964316, "bounded", 0.589646, 0.00622278, 0.00029791),
    "spinning-5": (4.0, 0.05, "spinning", 194.439, "bounded", 0.729241, 0.0123779, 0.00079342),
    "spinning-10": (4.0, 0.05, "spinning", 119.098, "bounded", 0.659378, 0.00989085,
                    0.00120251),  # 10 rings, 6 s
    "low-1hz-d4-5": (1.0, 0.04, "bounded", 3.01419, "bounded", 0.750231, 0.00990063,
                     0.000531774),
    "low-2hz-d4-5": (2.0, 0.04, "spinning", 68.6503, "bounded", 0.695424, 0.0105179,
                     0.000498599),
    "low-4hz-d4-5": (4.0, 0.04, "spinning", 47.1097, "bounded", 0.77529, 0.0132846,
                     0.000592312),
    "low-6hz-d4-5": (6.0, 0.04, "spinning", 115.184, "bounded", 0.992426, 0.0140172,
                     0.000719946),
    "low-6hz-d4-10": (6.0, 0.04, "spinning", 115.184, "bounded", 1.0043, 0.0108672,
                      0.00636301),  # 10 rings, the 5-ring shell's nearest to spinning
    # the drive at the 10-ring mesh's flapping frequency (converged), its subharmonics and
    # 2 f_flap, d = 5 cm, 1 s (dt 1 ms; 0.5 ms at 2 f_flap)
    "flap-x1-10": (55.2416, 0.05, "bounded", 0.193818, "bounded", 0.633824, 0.0083498,
                   0.000462232),
    "flap-x1/2-10": (27.6208, 0.05, "bounded", 0.536712, "bounded", 0.489351, 0.0073202,
                     0.000808003),
    "flap-x1/3-10": (18.4139, 0.05, "bounded", 11.8801, "bounded", 0.615127, 0.00774743,
                     0.00137141),
    "flap-x2-10": (110.483, 0.05, "bounded", 0.0594139, "bounded", 0.739846, 0.00717049,
                   0.00026467),
}
# flap-*-10: the shell's mean Bonnet angle over the last 0.5 s (rad), from
# benchmarks/shell-study-series.csv: the rectified offset of the 5-ring run, at 10 rings
FLAP_OFFSET_10 = {"flap-x1-10": 0.394, "flap-x1/2-10": 0.212, "flap-x1/3-10": 0.191,
                  "flap-x2-10": 0.459}


def _driven(claims):
    q = "; ".join(f"{n} rings {f:.2f} Hz, t_relax {1e3 * t:.2f} ms, Q {k:.2f}"
                  for n, f, t, k in FLAPPING_QUALITY)
    fine = FLAPPING_QUALITY[-1][3]
    claims.append(paper_claim(
        "shell.flapping_quality", SECTION,
        "the flapping mode is a standing wave a periodic drive can pump: underdamped with a "
        "resonant gain Q = pi f t_relax above 1 under the sheet's own Kelvin–Voigt damping "
        "(paper-free-aged's tau; 1 = yes)",
        sp.Integer(1), sp.Integer(int(fine > 1)), expect="differs",
        because=f"model's verdict: Q = {fine:.2f} converged in the mesh ({q}); the Bonnet "
        f"mode's Q is {BONNET_QUALITY_20} at 20 rings. The viscosity that gives the Bonnet "
        "mode t_relax ~ 1/6 s damps a membrane mode at 55 Hz in 4.6 ms (dissipation ~ "
        "tau omega^2): a drive at its frequency gets no resonant gain, so flapping that "
        "'emerged at high frequencies' is not a resonance of this sheet",
        paper_text="a flapping mode ... resemblance to a standing wave"))
    f, pendulum, offset, flapping, residual, crossings = FLAP_DRIVE_5
    labels = {"flap-x1-10": "f_flap", "flap-x1/2-10": "f_flap/2", "flap-x1/3-10": "f_flap/3",
              "flap-x2-10": "2 f_flap"}
    flap10 = "; ".join(
        f"{labels[k]} = {v[0]:.4g} Hz: shell {v[4]} (|theta| to {v[5]:.2f} rad, mean "
        f"{FLAP_OFFSET_10[k]:.2f} rad late, flapping {1e3 * v[7]:.2f} mm late), pendulum "
        f"{v[2]} after the transient (|theta| to {v[3]:.3g} rad)"
        for k, v in DRIVEN.items() if k in labels)
    claims.append(paper_claim(
        "shell.flapping_drive_spinning", SECTION,
        "a drive at the flapping mode's frequency makes the flapping couple to the Bonnet "
        "isometry and induces spinning (1 = the shell spins)",
        sp.Integer(1), sp.Integer(int(crossings >= 2 or any(
            DRIVEN[k][4] == "spinning" for k in labels))), expect="differs",
        because=f"model's verdict at 5 rings (its flapping mode is at {f} Hz, 55 Hz "
        f"converged): driven at {f} Hz with d = 5 cm the shell stays "
        f"bounded ({crossings} crossings over the top in 1.5 s), its flapping amplitude "
        f"steady at {flapping} mm, but its Bonnet angle settles {offset} rad off the "
        f"preferred one, where the pendulum of the same drive stays within {pendulum} rad: "
        "a rectified (time-averaged) force of the fast local response near the magnet "
        f"(non-isometric residual up to {residual} mm), which the pendulum cannot have. At "
        f"10 rings (the mode converged, 1 s): {flap10}: no drive near the flapping mode or "
        "its subharmonics makes the shell spin, and its flapping does not grow beyond "
        f"{1e3 * max(DRIVEN[k][7] for k in labels):.1f} mm; the offset persists at 10 rings "
        f"(f_flap: {FLAP_OFFSET_10['flap-x1-10']:.2f} rad against {offset} at 5)",
        paper_text="can couple to the Bonnet isometry, inducing spinning modes"))
    _driven_regimes(claims)


def _driven_regimes(claims):
    b, s, s10 = DRIVEN["bounded-5"], DRIVEN["spinning-5"], DRIVEN["spinning-10"]
    same = b[2] == b[4] and s[2] == s[4] and s10[2] == s10[4]
    claims.append(paper_claim(
        "shell.driven_regimes", SECTION,
        "the paper's driven scenes keep their regimes when the sheet is the full shell: "
        "paper-bounded (1 Hz, d = 7 cm) bounded and paper-spinning (4 Hz, d = 5 cm) spinning, "
        "as the reduced pendulum has them (1 = both)",
        sp.Integer(1), sp.Integer(int(same)), expect="differs",
        because=f"model's verdict at 5 rings (dt 2 ms): paper-bounded is bounded in both, the "
        f"shell's Bonnet angle swinging to {b[5]:.2f} rad against the pendulum's {b[3]:.2f}; "
        f"paper-spinning spins as the pendulum ({s[3]:.0f} rad turned in 10 s) and stays "
        f"bounded as the shell (|theta| <= {s[5]:.2f} rad, no crossing over the top), and so "
        f"at 10 rings, where the modes have converged (6 s: |theta| <= {s10[5]:.2f} rad, "
        f"residual {1e3 * s10[6]:.1f} mm): the sheet magnet's pull bends the edge it is glued "
        f"to off the family, by up to {1e3 * s[6]:.1f} mm (the shell's non-isometric "
        "residual), where the pendulum is isometric by construction; the drive's work goes "
        "into that local bending and its viscous loss. With our Y = 1 MPa estimate the magnet's "
        "force (~0.5 N at 5 cm, coaxial dipoles) bends the 3 mm plate by a centimetre or so "
        "(cantilever estimate F L^2 / D ~ 3 cm over the 6 cm radius)",
        paper_text="Fig. 3c: bounded oscillations at f = 1 Hz, d = 7 cm; spinning at f = 4 Hz, "
                   "d = 5 cm"))
    low = {k: v for k, v in DRIVEN.items() if k.startswith("low-") and k.endswith("-5")}
    fine = DRIVEN["low-6hz-d4-10"]
    rows = "; ".join(f"{v[0]:g} Hz: pendulum {v[2]} (|theta| to {v[3]:.3g} rad), shell {v[4]} "
                     f"(to {v[5]:.2f} rad, residual {1e3 * v[6]:.1f} mm, flapping "
                     f"{1e3 * v[7]:.2f} mm late)" for v in low.values())
    claims.append(paper_claim(
        "shell.small_d_spinning", SECTION,
        "at the paper's small rotor distance (d = 4 cm) a drive in its 1-6 Hz spins the sheet "
        "(the full shell; 1 = it spins at one of the frequencies run)",
        sp.Integer(1), sp.Integer(int(any(v[4] == "spinning" for v in (*low.values(), fine)))),
        expect="differs",
        because=f"model's verdict at 5 rings, dt 2 ms, 6 s: {rows}. At 10 rings, 6 Hz: shell "
        f"{fine[4]} (to {fine[5]:.2f} rad, residual {1e3 * fine[6]:.1f} mm; the flapping "
        f"projection peaks at {1e3 * fine[7]:.1f} mm once a cycle of the locked 1.5 s orbit, "
        "as the magnet bends the edge), the pendulum spinning. The shell never goes over "
        "the top, whatever the pendulum does; its flapping amplitude stays steady (no growth: "
        "the mode's Q is ~0.8, shell.flapping_quality), so flapping does not induce spinning "
        "either; the edge under the magnet bends instead (see shell.driven_regimes)",
        paper_text="spinning for small d (Fig. 3b)"))
