"""Symbolic rigid-body trees: composite rigid body algorithm (mass matrix) and recursive
Newton-Euler (bias forces) written as SymPy spatial algebra, for straight-line C++ code.

Conventions (Featherstone, "Rigid Body Dynamics Algorithms", 2008):
- spatial motion vectors are [angular; linear], spatial force vectors [moment; force];
- every body has its own frame; quantities of a body are expressed in that frame;
- X_i is the Pluecker transform from the parent's coordinates to body i's coordinates;
- the root may be a floating base whose generalised velocities are its body-frame twist
  [omega_B; v_B] (quasi-velocities), so that d/dt of those six states is the spatial
  acceleration of the base in its own coordinates.

The world frame W is ISO 8855-like: x forward, y left, z up.

The result is M(q) u_dot = tau + Q_ext - C(q, u), built from the bias force C (gravity and
velocity products, by RNEA with zero accelerations) and from the generalised forces of applied
point forces and joint forces.
"""

import sympy as sp

Z3 = sp.zeros(3, 1)


def skew(v):
    """Cross-product matrix: skew(a) * b == a x b."""
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def rot_x(c, s):
    """Rotation matrix (child to parent coordinates) for a rotation about x by an angle with cos c, sin s."""
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(c, s):
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(c, s):
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


_ROT = {"x": rot_x, "y": rot_y, "z": rot_z}
_UNIT = {"x": sp.Matrix([1, 0, 0]), "y": sp.Matrix([0, 1, 0]), "z": sp.Matrix([0, 0, 1])}


def _xform(E, r):
    """Pluecker motion transform for coordinates rotated by E (parent->child) and child origin at r (parent coordinates)."""
    X = sp.zeros(6, 6)
    X[0:3, 0:3] = E
    X[3:6, 3:6] = E
    X[3:6, 0:3] = -E * skew(r)
    return X


def _cross_motion(v):
    w, l = v[0:3, 0], v[3:6, 0]
    X = sp.zeros(6, 6)
    X[0:3, 0:3] = skew(w)
    X[3:6, 3:6] = skew(w)
    X[3:6, 0:3] = skew(l)
    return X


def _cross_force(v):
    return -_cross_motion(v).T


def _symmetric(M):
    """The upper triangle mirrored: a symmetric product computed once per pair of entries."""
    M = sp.Matrix(M)
    for i in range(M.shape[0]):
        for j in range(i):
            M[i, j] = M[j, i]
    return M


def _inertia_params(I):
    """(mass, first moment h = m c, 3 x 3 rotational inertia about the origin) of a spatial inertia."""
    C = I[0:3, 3:6]  # = skew(h)
    return I[3, 3], sp.Matrix([C[2, 1], C[0, 2], C[1, 0]]), sp.Matrix(I[0:3, 0:3])


def _inertia_matrix(mass, h, inertia_O):
    """The 6 x 6 spatial inertia of the ten parameters (inverse of _inertia_params)."""
    I = sp.zeros(6, 6)
    I[0:3, 0:3] = inertia_O
    I[0:3, 3:6] = skew(h)
    I[3:6, 0:3] = skew(h).T
    I[3:6, 3:6] = mass * sp.eye(3)
    return I


def spatial_inertia(mass, com, inertia_com):
    """Spatial inertia about the body origin for a mass with its centre at `com` (body frame) and
    3x3 rotational inertia `inertia_com` about the centre of mass."""
    c = sp.Matrix(com)
    C = skew(c)
    I = sp.zeros(6, 6)
    I[0:3, 0:3] = sp.Matrix(inertia_com) + mass * C * C.T
    I[0:3, 3:6] = mass * C
    I[3:6, 0:3] = mass * C.T
    I[3:6, 3:6] = mass * sp.eye(3)
    return I


class Body:
    def __init__(self, name, parent, joint, axis, q, u, E_tree, r_tree, inertia):
        self.name = name
        self.parent = parent  # index, or -1 for the root
        self.joint = joint  # "free", "revolute", "prismatic", "fixed"
        self.axis = axis
        self.q = q  # joint coordinate symbol (None for free/fixed)
        self.u = u  # list of generalised velocity symbols of this joint
        self.E_tree = E_tree
        self.r_tree = r_tree
        self.inertia = inertia
        self.ext_forces = []  # spatial forces (body coordinates) applied to this body


class Tree:
    """A kinematic tree of rigid bodies with one free-floating root.

    Trigonometric functions of joint angles enter as the symbols given to the joint (cos, sin), so
    the expressions stay polynomial and the generated code evaluates each sin/cos once.
    """

    def __init__(self, gravity_W, let=None):
        """let(name, expr) -> symbol, optional: names intermediate vectors (rotations, velocities,
        composite inertias, RNEA accelerations and forces) so each is evaluated once in the
        generated code, as a recursive algorithm would, with structural zeros kept symbolic."""
        self.bodies = []
        self.gravity_W = sp.Matrix(gravity_W)
        self._let = let

    def _named(self, M, name):
        if self._let is None:
            return M
        self._names = getattr(self, "_names", {})
        if name in self._names:  # a second pass (e.g. bias without applied forces): a fresh name
            self._names[name] += 1
            name = f"{name}_v{self._names[name]}"
        else:
            self._names[name] = 1
        M = sp.Matrix(M)
        out = sp.zeros(*M.shape)
        done = {}
        for i in range(M.shape[0]):
            for j in range(M.shape[1]):
                e = M[i, j]
                if e in done:  # identical entries (a symmetric matrix) share one name
                    out[i, j] = done[e]
                    continue
                if e.is_number or e.is_Symbol or (e.is_Mul and len(e.args) == 2 and e.args[0].is_number
                                                  and e.args[1].is_Symbol):
                    out[i, j] = e
                else:
                    out[i, j] = self._let(f"{name}_{i}{j}" if M.shape[1] > 1 else f"{name}_{i}", e)
                    done[e] = out[i, j]
        return out

    # --- construction -----------------------------------------------------------------------
    def add_floating_base(self, name, position_W, R_WB, twist_B, inertia):
        """Root body: position_W (3 symbols), R_WB (3x3, body->world), twist_B = [wx, wy, wz, vx, vy, vz]."""
        assert not self.bodies
        b = Body(name, -1, "free", None, None, list(twist_B), sp.eye(3), Z3, inertia)
        b.p_W = sp.Matrix(position_W)
        b.R_WB = R_WB
        self.bodies.append(b)
        return 0

    def add_body(self, name, parent, joint, axis, q, u, inertia, E_tree=None, r_tree=None, cs=None):
        """Add body `name` on `parent` through a joint placed at r_tree (parent coordinates) with
        orientation E_tree (parent->joint). joint: "revolute" or "prismatic" about/along axis
        "x", "y", "z" (or "-x", "-y", "-z") of the joint frame, or "fixed". For a revolute joint
        cs = (cos q, sin q) symbols."""
        E_tree = sp.eye(3) if E_tree is None else sp.Matrix(E_tree)
        r_tree = Z3 if r_tree is None else sp.Matrix(r_tree)
        parent = self._idx(parent)
        b = Body(name, parent, joint, axis, q, [] if joint == "fixed" else [u], E_tree, r_tree, inertia)
        b.cs = cs
        self.bodies.append(b)
        return len(self.bodies) - 1

    def index(self, name):
        for i, b in enumerate(self.bodies):
            if b.name == name:
                return i
        raise KeyError(name)

    # --- kinematics -------------------------------------------------------------------------
    def _joint(self, b):
        """(E, r) of the joint: coordinate rotation parent-joint -> child, and child origin in joint coordinates."""
        sign, ax = (-1, b.axis[1]) if b.axis and b.axis.startswith("-") else (1, b.axis)
        if b.joint == "revolute":
            c, s = b.cs
            return _ROT[ax](c, sign * s).T, Z3
        if b.joint == "prismatic":
            return sp.eye(3), _UNIT[ax] * sign * b.q
        return sp.eye(3), Z3

    def _motion_subspace(self, b):
        if b.joint == "free":
            return sp.eye(6)
        if b.joint == "fixed":
            return sp.zeros(6, 0)
        S = sp.zeros(6, 1)
        sign, ax = (-1, b.axis[1]) if b.axis.startswith("-") else (1, b.axis)
        k = {"x": 0, "y": 1, "z": 2}[ax]
        S[k if b.joint == "revolute" else 3 + k, 0] = sign
        return S

    def _prepare(self):
        """Kinematics of the bodies added since the last call (bodies may be added at any time)."""
        start = getattr(self, "_n_prepared", 0)
        if start == len(self.bodies):
            return
        n = sum(len(b.u) for b in self.bodies[:start])
        for b in self.bodies[start:]:
            b.S = self._motion_subspace(b)
            b.u_index = list(range(n, n + len(b.u)))
            n += len(b.u)
            if b.parent < 0:
                b.X = sp.eye(6)
                b.E_total = sp.eye(3)
                b.r_total = Z3
                continue
            Ej, rj = self._joint(b)
            # child coords <- parent coords: rotation Ej*E_tree; child origin in parent coords: r_tree + E_tree^T rj
            b.E_total = Ej * b.E_tree
            b.r_total = b.r_tree + b.E_tree.T * rj
            b.X = _xform(b.E_total, b.r_total)
        self.n = n
        # world poses and spatial velocities (body coordinates)
        for b in self.bodies[start:]:
            u = sp.Matrix(b.u) if b.u else sp.zeros(0, 1)
            if b.parent < 0:
                b.v = u
                continue
            p = self.bodies[b.parent]
            b.R_WB = self._named(p.R_WB * b.E_total.T, f"R_W_{b.name}")
            b.p_W = self._named(p.p_W + p.R_WB * b.r_total, f"p_W_{b.name}")
            b.v = self._named(b.X * p.v + (b.S * u if b.u else sp.zeros(6, 1)), f"v_{b.name}")
        self._n_prepared = len(self.bodies)

    def u_symbols(self):
        self._prepare()
        return [s for b in self.bodies for s in b.u]

    def rotation_W(self, body):
        """3x3 rotation body -> world."""
        self._prepare()
        return self.bodies[self._idx(body)].R_WB

    def position_W(self, body, point_B):
        """World position of a point given in body coordinates."""
        self._prepare()
        b = self.bodies[self._idx(body)]
        return b.p_W + b.R_WB * sp.Matrix(point_B)

    def velocity_B(self, body, point_B):
        """Velocity of a material point of `body`, in body coordinates (linear in u)."""
        self._prepare()
        b = self.bodies[self._idx(body)]
        w, v = b.v[0:3, 0], b.v[3:6, 0]
        return v + w.cross(sp.Matrix(point_B))

    def velocity_W(self, body, point_B):
        b = self.bodies[self._idx(body)]
        return self.rotation_W(body) * self.velocity_B(body, point_B)

    def angular_velocity_B(self, body):
        self._prepare()
        return self.bodies[self._idx(body)].v[0:3, 0]

    def _idx(self, body):
        return body if isinstance(body, int) else self.index(body)

    # --- applied forces ---------------------------------------------------------------------
    def apply_force_W(self, body, point_B, force_W):
        """A force given in world coordinates acting at a point given in body coordinates."""
        self._prepare()
        b = self.bodies[self._idx(body)]
        f_B = b.R_WB.T * sp.Matrix(force_W)
        self.apply_force_B(body, point_B, f_B)

    def apply_force_B(self, body, point_B, force_B, moment_B=None):
        """A force (and optionally a pure moment) in body coordinates at a point in body coordinates."""
        b = self.bodies[self._idx(body)]
        f = sp.Matrix(force_B)
        n = sp.Matrix(point_B).cross(f)
        if moment_B is not None:
            n = n + sp.Matrix(moment_B)
        b.ext_forces.append(sp.Matrix.vstack(n, f))

    def apply_joint_force(self, u_symbol, tau):
        """A generalised force on the coordinate whose velocity is u_symbol (virtual work tau * du)."""
        self._joint_forces = getattr(self, "_joint_forces", [])
        self._joint_forces.append((u_symbol, sp.sympify(tau)))

    def position_rel(self, body, point_B, ancestor):
        """Position of a point of `body` in the coordinates of one of its ancestors."""
        self._prepare()
        i, a = self._idx(body), self._idx(ancestor)
        p = sp.Matrix(point_B)
        while i != a:
            b = self.bodies[i]
            if b.parent < 0:
                raise ValueError(f"{ancestor} is not an ancestor of {body}")
            p = b.r_total + b.E_total.T * p
            i = b.parent
        return p

    # --- dynamics ---------------------------------------------------------------------------
    def generalised_forces(self):
        """Vector of the joint forces given by apply_joint_force, in the order of u_symbols()."""
        us = self.u_symbols()
        Q = sp.zeros(len(us), 1)
        for u, tau in getattr(self, "_joint_forces", []):
            Q[us.index(u), 0] += tau
        return Q

    def equations(self):
        """(M, rhs) with M u_dot = rhs = Q_joint - (C - Q_ext)."""
        return self.mass_matrix(), self.generalised_forces() - self.bias()

    def mass_matrix(self):
        """Composite rigid body algorithm. Returns the symmetric n x n mass matrix.

        Composite inertias are carried as their ten parameters (mass, first moment h = m c,
        rotational inertia about the body origin) rather than as 6 x 6 matrices: moving one to
        the parent's coordinates is then a rotation of h and of the 3 x 3 inertia plus the
        parallel-axis terms, about half the arithmetic of X^T I X."""
        self._prepare()
        n = self.n
        M = sp.zeros(n, n)
        Ic = [_inertia_params(b.inertia) for b in self.bodies]
        for i in reversed(range(len(self.bodies))):
            b = self.bodies[i]
            if b.parent >= 0:
                m, h, Ib = Ic[i]
                R, r = b.E_total.T, b.r_total  # child -> parent rotation, child origin in the parent
                hr = R * h
                h_p = self._named(m * r + hr, f"h_{b.name}_in_parent")
                I_p = _symmetric(R * Ib * R.T + (m * r.dot(r) + 2 * r.dot(hr)) * sp.eye(3)
                                 - m * r * r.T - r * hr.T - hr * r.T)
                I_p = self._named(I_p, f"Ibar_{b.name}_in_parent")
                pm, ph, pI = Ic[b.parent]
                Ic[b.parent] = (pm + m, ph + h_p, pI + I_p)
        for i in reversed(range(len(self.bodies))):
            b = self.bodies[i]
            if not b.u:
                continue
            F = _inertia_matrix(*Ic[i]) * b.S
            blk = b.S.T * F
            for r, ir in enumerate(b.u_index):
                for c, ic in enumerate(b.u_index):
                    M[ir, ic] = blk[r, c]
            j = i
            while self.bodies[j].parent >= 0:
                F = self.bodies[j].X.T * F
                j = self.bodies[j].parent
                bj = self.bodies[j]
                if not bj.u:
                    continue
                blk = bj.S.T * F  # rows: joint j dofs, cols: joint i dofs
                for r, jr in enumerate(bj.u_index):
                    for c, ic in enumerate(b.u_index):
                        M[jr, ic] = blk[r, c]
                        M[ic, jr] = blk[r, c]
        return M

    def bias(self, external=True):
        """Recursive Newton-Euler with zero joint accelerations: C(q, u) - Q_ext, the generalised
        force needed to hold u_dot = 0 against gravity, velocity products and applied forces
        (external=False: gravity and velocity products only)."""
        self._prepare()
        nb = len(self.bodies)
        a = [None] * nb
        f = [None] * nb
        for i, b in enumerate(self.bodies):
            if b.parent < 0:
                g_B = b.R_WB.T * self.gravity_W
                a[i] = sp.Matrix.vstack(Z3, -g_B)  # gravity as a fictitious base acceleration
            else:
                vj = b.S * sp.Matrix(b.u) if b.u else sp.zeros(6, 1)
                a[i] = self._named(b.X * a[b.parent] + _cross_motion(b.v) * vj, f"a_{b.name}")
            f[i] = b.inertia * a[i] + _cross_force(b.v) * b.inertia * b.v
            for fe in (b.ext_forces if external else []):
                f[i] = f[i] - fe
        C = sp.zeros(self.n, 1)
        for i in reversed(range(nb)):
            b = self.bodies[i]
            if b.u:
                c = b.S.T * f[i]
                for r, ir in enumerate(b.u_index):
                    C[ir, 0] = c[r, 0]
            if b.parent >= 0:
                f[i] = self._named(f[i], f"f_{b.name}")
                f[b.parent] = f[b.parent] + b.X.T * f[i]
        return C

    def transmitted_wrench(self, body, u_dot):
        """Spatial force [moment; force] that the parent exerts on `body` through its joint, in
        body coordinates at the body origin, for generalised accelerations u_dot (symbols, in
        u_symbols() order): Newton-Euler over the subtree of `body`, gravity and applied forces
        included."""
        self._prepare()
        nb = len(self.bodies)
        root = self._idx(body)
        ud = dict(zip(self.u_symbols(), u_dot))
        a = [None] * nb
        for i, b in enumerate(self.bodies):
            acc = sp.Matrix([ud[s] for s in b.u]) if b.u else sp.zeros(0, 1)
            if b.parent < 0:
                a[i] = sp.Matrix(acc) + sp.Matrix.vstack(Z3, -b.R_WB.T * self.gravity_W)
            else:
                vj = b.S * sp.Matrix(b.u) if b.u else sp.zeros(6, 1)
                a[i] = b.X * a[b.parent] + _cross_motion(b.v) * vj + (b.S * acc if b.u else sp.zeros(6, 1))
        sub = {root}
        for i in range(root + 1, nb):
            if self.bodies[i].parent in sub:
                sub.add(i)
        f = {}
        for i in sorted(sub, reverse=True):
            b = self.bodies[i]
            fi = b.inertia * a[i] + _cross_force(b.v) * b.inertia * b.v
            for fe in b.ext_forces:
                fi = fi - fe
            for j in sub:
                if self.bodies[j].parent == i:
                    fi = fi + self.bodies[j].X.T * f[j]
            f[i] = fi
        return f[root]

    def _mass_com_W(self):
        """(mass, world position of its centre of mass) of every body with mass."""
        self._prepare()
        out = []
        for b in self.bodies:
            mass = b.inertia[3, 3]
            if mass == 0:
                continue
            C = b.inertia[0:3, 3:6]  # = mass * skew(com)
            com = sp.Matrix([C[2, 1], C[0, 2], C[1, 0]]) / mass
            out.append((mass, b.p_W + b.R_WB * com))
        return out

    def gravity_potential(self):
        """-sum m_i g_W . p_com_i: the potential energy of gravity (zero at the world origin)."""
        return sum(-mass * (self.gravity_W.T * p)[0, 0] for mass, p in self._mass_com_W())

    def centre_of_mass_W(self):
        """World position of the whole tree's centre of mass."""
        parts = self._mass_com_W()
        total = sum(mass for mass, _ in parts)
        return sum((mass * p for mass, p in parts), sp.zeros(3, 1)) / total

    def kinetic_energy(self):
        """0.5 * sum v_i^T I_i v_i (for tests of the generated code)."""
        self._prepare()
        return sum((b.v.T * b.inertia * b.v)[0, 0] for b in self.bodies) / 2
