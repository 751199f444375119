"""The model description that a file in codegen_in/models/ builds, and that emit.py turns into C++.

A model has parameters (from its parameter file), continuous states, inputs and outputs, each with
a name that carries its unit, a unit string and a description. Its equations are SymPy expressions:
- der(state, expr): an explicit first-order equation;
- mechanics(M, rhs, states): d(states)/dt = M^-1 rhs, with M symmetric positive definite
  (the generated code solves it with a sparse LDL^T factorisation in the tree's leaves-first order);
- let(name, expr): a named intermediate (evaluated once, visible in the generated code);
- lanes(name, lanes): a group of lets computed alike for several lanes (four wheels ...), which
  the generated code evaluates as one 4-wide vector computation (see LaneGroup);
- output(name, unit, description, expr): outputs may use states, inputs, parameters, lets and the
  state derivatives (dot(state)).
"""

import sympy as sp

from . import params as params_mod


class Signal:
    def __init__(self, name, unit, description, symbol, default=0.0):
        self.name = name
        self.unit = unit
        self.description = description
        self.symbol = symbol
        self.default = default


class ModelError(Exception):
    pass


class LaneGroup:
    """The same equations for up to four lanes (the wheels, the struts), written once.

    input(name, per_lane) gives the generic symbol of a value that differs per lane; let(pattern,
    expr) defines a named result from generic symbols, parameters and anything shared by the
    lanes, and creates one ordinary scalar let per lane (pattern with "{lane}" replaced), so every
    other use of the model (outputs, energies, tests) sees plain lets. The emitter computes the
    group's lets four lanes at a time (detail::v4d) instead of once per lane.
    """

    def __init__(self, model, name, lanes, lane_names=None):
        if not 2 <= len(lanes) <= 4:
            raise ModelError(f"{model.name}: lane group {name!r} needs 2 to 4 lanes, not {len(lanes)}")
        self.model = model
        self.name = name
        self.lanes = list(lanes)
        self.lane_names = list(lane_names) if lane_names is not None else list(lanes)
        self.inputs = []  # (generic symbol, [per-lane atom])
        self.outs = []  # (generic symbol, generic expr, [per-lane let symbol], unit, comment pattern)
        self._sub = [dict() for _ in self.lanes]  # per lane: generic symbol -> lane symbol
        self._generic = set()

    def _symbol(self, name):
        sym = sp.Symbol(f"{self.name}_{name}", real=True)
        if sym in self._generic:
            raise ModelError(f"{self.model.name}: lane group {self.name}: duplicate name {name!r}")
        self._generic.add(sym)
        return sym

    def input(self, name, per_lane):
        """A value per lane: atoms (states, inputs, parameters, lets) or expressions, which become lets."""
        if len(per_lane) != len(self.lanes):
            raise ModelError(f"{self.model.name}: lane group {self.name}: input {name!r} has {len(per_lane)} "
                             f"values for {len(self.lanes)} lanes")
        sym = self._symbol(name)
        atoms = []
        for lane, e in zip(self.lanes, per_lane):
            e = sp.sympify(e)
            atoms.append(e if e.is_Atom else self.model.let(f"{self.name}_{name}_{lane}", e))
        self.inputs.append((sym, atoms))
        for sub, a in zip(self._sub, atoms):
            sub[sym] = a
        return sym

    def let(self, pattern, expr, unit="", comment=""):
        """A named result; pattern and comment may use {lane} and {lane_name} (from lane_names)."""
        if "{lane}" not in pattern:
            raise ModelError(f"{self.model.name}: lane group {self.name}: let name {pattern!r} lacks {{lane}}")
        expr = sp.sympify(expr)
        base = pattern.replace("_{lane}", "").replace("{lane}_", "").replace("{lane}", "")
        sym = self._symbol(base[len(self.name) + 1:] if base.startswith(self.name + "_") else base)
        lane_syms = []
        for i, (lane, sub) in enumerate(zip(self.lanes, self._sub)):
            text = comment.format(lane=lane, lane_name=self.lane_names[i])
            lane_syms.append(self.model.let(pattern.format(lane=lane), expr.xreplace(sub), unit, text))
            sub[sym] = lane_syms[-1]
        self.outs.append((sym, expr, lane_syms, unit, comment))
        return sym

    def lane(self, generic, i):
        """The scalar symbol of generic input or let `generic` in lane i."""
        return self._sub[i][generic]


class Model:
    def __init__(self, name, description, params_files, source_files, solver="ode4", step_s=0.0005,
                 kind="continuous", sample_time_s=None, drop_unused_params=False):
        """kind "continuous" (states with derivatives, a baked-in `solver` at `step_s`) or "discrete"
        (states with next values, updated every `sample_time_s`). drop_unused_params: a model that
        shares another's parameter files keeps only the parameters it uses."""
        if kind not in ("continuous", "discrete"):
            raise ModelError(f"{name}: kind must be continuous or discrete, not {kind!r}")
        if kind == "discrete" and not sample_time_s:
            raise ModelError(f"{name}: a discrete model needs sample_time_s")
        self.kind = kind
        self.sample_time_s = sample_time_s
        self.drop_unused_params = drop_unused_params
        self.rigid_bias = None  # set to tree.bias(external=False) to export mass_matrix_raw / rigid_bias_raw
        self.rigid_wrench = None  # (body, tree.transmitted_wrench(body, ud), ud) to export <body>_wrench_raw
        self.name = name
        self.description = description
        self.source_files = list(source_files)  # repository-relative, for the banner
        self.params_files = list(params_files)  # absolute paths
        if solver not in ("ode1", "ode2", "ode3", "ode4", "ode5"):
            raise ModelError(f"{name}: unknown baked-in solver {solver!r}")
        self.solver = solver
        self.step_s = step_s
        plist = []
        for f in self.params_files:
            plist += params_mod.load(f)[1]
        self.params = []
        self._param_by_name = {}
        for p in plist:
            if p.name in self._param_by_name:
                raise ModelError(f"{name}: parameter {p.name} is defined in more than one parameter file")
            s = Signal(p.name, p.unit, p.description, sp.Symbol(p.name, real=True), p.value)
            s.source = p.source
            s.range = p.range
            self.params.append(s)
            self._param_by_name[p.name] = s
        self._used_params = set()
        self.states = []
        self.inputs = []
        self.outputs = []
        self.lets = []  # (symbol, expr, unit, comment)
        self.lane_groups = []
        self.index_sets = []  # (name, [member]): families of signal names in <model>_signals.h
        self.ders = {}  # state symbol -> expr
        self.initial = {}  # state symbol -> expr of parameters
        self.mech = None
        self._names = set(self._param_by_name)
        self._dot = {}

    # --- declarations -------------------------------------------------------------------------
    def _check_name(self, name):
        if name in self._names:
            raise ModelError(f"{self.name}: duplicate name {name!r}")
        if not name.replace("_", "").isalnum() or not name[0].isalpha():
            raise ModelError(f"{self.name}: bad name {name!r}")
        self._names.add(name)

    def p(self, name):
        """The symbol of a parameter from the parameter file."""
        if name not in self._param_by_name:
            raise ModelError(f"{self.name}: parameter {name!r} is not in {', '.join(self.params_files)}")
        self._used_params.add(name)
        return self._param_by_name[name].symbol

    def state(self, name, unit, description, initial=0):
        self._check_name(name)
        s = Signal(name, unit, description, sp.Symbol(name, real=True))
        self.states.append(s)
        self.initial[s.symbol] = sp.sympify(initial)
        return s.symbol

    def input(self, name, unit, description, default=0.0):
        self._check_name(name)
        s = Signal(name, unit, description, sp.Symbol(name, real=True), default)
        self.inputs.append(s)
        return s.symbol

    def let(self, name, expr, unit="", comment=""):
        self._check_name(name)
        sym = sp.Symbol(name, real=True)
        self.lets.append((sym, sp.sympify(expr), unit, comment))
        return sym

    def lanes(self, name, lanes, lane_names=None):
        """A LaneGroup: equations written once for up to four lanes, computed as one vector."""
        self._check_name(name)
        g = LaneGroup(self, name, lanes, lane_names)
        self.lane_groups.append(g)
        return g

    def index_set(self, name, members):
        """Names a set of things the model has several of (the joints slew, boom, arm, tool). Every
        family of states, inputs, outputs or parameters whose names differ only in the member
        (joint_slew_rad ... joint_tool_rad) gets an array of those names in this order in the
        generated <model>_signals.h (out::joint_rad), so hand-written code loops over them."""
        if any(n == name for n, _ in self.index_sets):
            raise ModelError(f"{self.name}: index set {name!r} declared twice")
        if len(members) < 2 or len(set(members)) != len(members):
            raise ModelError(f"{self.name}: index set {name!r} needs two or more distinct members, not {members}")
        for mem in members:
            if not mem.replace("_", "").isalnum() or not mem[0].isalpha() or mem != mem.strip("_"):
                raise ModelError(f"{self.name}: index set {name!r}: bad member {mem!r}")
        self.index_sets.append((name, list(members)))

    def next(self, state, expr):
        """Discrete models: the state's value at the next sample."""
        if self.kind != "discrete":
            raise ModelError(f"{self.name}: next() is for discrete models; use der()")
        self.der(state, expr)

    def der(self, state, expr):
        if state in self.ders or (self.mech and state in self.mech[2]):
            raise ModelError(f"{self.name}: derivative of {state} given twice")
        self.ders[state] = sp.sympify(expr)

    def mechanics(self, M, rhs, states):
        if self.mech is not None:
            raise ModelError(f"{self.name}: mechanics() given twice")
        for s in states:
            if s in self.ders:
                raise ModelError(f"{self.name}: derivative of {s} given twice")
        self.mech = (sp.Matrix(M), sp.Matrix(rhs), list(states))

    def dot(self, state):
        """Symbol for d(state)/dt, usable in outputs."""
        if state not in self._dot:
            self._dot[state] = sp.Symbol("d_" + state.name, real=True)
        return self._dot[state]

    def output(self, name, unit, description, expr):
        # outputs have their own namespace: an output may carry a state's name when it is that state
        if any(o.name == name for o in self.outputs):
            raise ModelError(f"{self.name}: duplicate output {name!r}")
        s = Signal(name, unit, description, sp.Symbol("y_" + name, real=True))
        s.expr = sp.sympify(expr)
        self.outputs.append(s)
        return s.symbol

    # --- checks -------------------------------------------------------------------------------
    def validate(self):
        have = set(self.ders) | (set(self.mech[2]) if self.mech else set())
        for s in self.states:
            if s.symbol not in have:
                raise ModelError(f"{self.name}: state {s.name} has no derivative")
        unused = [p.name for p in self.params if p.name not in self._used_params]
        if unused and self.drop_unused_params:
            self.params = [p for p in self.params if p.name in self._used_params]
            unused = []
        if unused:
            raise ModelError(f"{self.name}: parameters never used by the model: {', '.join(unused)}")
        known = {s.symbol for s in self.states + self.inputs + self.params}
        known |= {sym for sym, _, _, _ in self.lets}
        known.add(sp.Symbol("t", real=True))
        dots = set(self._dot.values())
        exprs = list(self.ders.values()) + [e for _, e, _, _ in self.lets]
        if self.mech:
            exprs += list(self.mech[0]) + list(self.mech[1])
        for e in exprs:
            bad = e.free_symbols - known
            if bad:
                raise ModelError(f"{self.name}: unknown symbols {sorted(map(str, bad))} in equations")
        for g in self.lane_groups:
            generic = {sym for sym, _ in g.inputs} | {sym for sym, _, _, _, _ in g.outs}
            for sym, e, _, _, _ in g.outs:
                bad = e.free_symbols - known - generic
                if bad:
                    raise ModelError(f"{self.name}: unknown symbols {sorted(map(str, bad))} in lane group "
                                     f"{g.name}, {sym.name}")
        for o in self.outputs:
            bad = o.expr.free_symbols - known - dots
            if bad:
                raise ModelError(f"{self.name}: unknown symbols {sorted(map(str, bad))} in output {o.name}")
        for s, e in self.initial.items():
            bad = e.free_symbols - {p.symbol for p in self.params}
            if bad:
                raise ModelError(f"{self.name}: initial value of {s} uses non-parameters {sorted(map(str, bad))}")
