"""C++ emission: Embedded-Coder-like structs and entry points, common subexpressions eliminated.

Output is a pure function of the model description: no dates, no host names, no SymPy version,
no iteration over unordered containers. emit() returns {relative path: text}.
"""

import re

import sympy as sp
from sympy.printing.cxx import CXX17CodePrinter
from sympy.printing.precedence import precedence

from . import GENERATOR, jacobian

# Butcher tableaus of the fixed-step solvers a model may bake into its step() (Simulink names).
TABLEAUS = {
    "ode1": ([], [1], [0]),
    "ode2": ([[1]], [sp.Rational(1, 2), sp.Rational(1, 2)], [0, 1]),
    "ode3": (
        [[sp.Rational(1, 2)], [0, sp.Rational(3, 4)], [sp.Rational(2, 9), sp.Rational(1, 3), sp.Rational(4, 9)]],
        [sp.Rational(2, 9), sp.Rational(1, 3), sp.Rational(4, 9), 0],
        [0, sp.Rational(1, 2), sp.Rational(3, 4), 1],
    ),
    "ode4": (
        [[sp.Rational(1, 2)], [0, sp.Rational(1, 2)], [0, 0, 1]],
        [sp.Rational(1, 6), sp.Rational(1, 3), sp.Rational(1, 3), sp.Rational(1, 6)],
        [0, sp.Rational(1, 2), sp.Rational(1, 2), 1],
    ),
    "ode5": (
        [
            [sp.Rational(1, 5)],
            [sp.Rational(3, 40), sp.Rational(9, 40)],
            [sp.Rational(44, 45), sp.Rational(-56, 15), sp.Rational(32, 9)],
            [sp.Rational(19372, 6561), sp.Rational(-25360, 2187), sp.Rational(64448, 6561), sp.Rational(-212, 729)],
            [sp.Rational(9017, 3168), sp.Rational(-355, 33), sp.Rational(46732, 5247), sp.Rational(49, 176),
             sp.Rational(-5103, 18656)],
        ],
        [sp.Rational(35, 384), 0, sp.Rational(500, 1113), sp.Rational(125, 192), sp.Rational(-2187, 6784),
         sp.Rational(11, 84)],
        [0, sp.Rational(1, 5), sp.Rational(3, 10), sp.Rational(4, 5), sp.Rational(8, 9), 1],
    ),
}


class _Printer(CXX17CodePrinter):
    """Plain doubles; small integer powers as products; no std::pow for squares."""

    _sqrt = "std::sqrt"

    def _print_Pow(self, expr):
        b, e = expr.base, expr.exp
        if e.is_Integer and 1 < abs(int(e)) <= 4:
            bs = self.parenthesize(b, 100)
            prod = "*".join([bs] * abs(int(e)))
            return f"({prod})" if e > 0 else f"(1.0/({prod}))"
        if e == -1:
            return f"(1.0/{self.parenthesize(b, 100)})"
        if e == sp.Rational(1, 2):
            return f"{self._sqrt}({self._print(b)})"
        if e == sp.Rational(-1, 2):
            return f"(1.0/{self._sqrt}({self._print(b)}))"
        if e == sp.Rational(3, 2):
            return f"({self.parenthesize(b, 100)}*{self._sqrt}({self._print(b)}))"
        if e == sp.Rational(1, 4):
            return f"{self._sqrt}({self._sqrt}({self._print(b)}))"
        if e == sp.Rational(-1, 4):
            return f"(1.0/{self._sqrt}({self._sqrt}({self._print(b)})))"
        if e == sp.Rational(3, 4):
            return f"({self._print(sp.Pow(b, sp.Rational(1, 2), evaluate=False))}*{self._sqrt}({self._sqrt}({self._print(b)})))"
        return f"std::pow({self._print(b)}, {self._print(e)})"

    def _truth(self, c):
        # A condition the CSE took out of a Piecewise is a double temporary holding 0.0 or 1.0: test
        # it explicitly (the implicit double-to-bool conversion is what compilers warn about).
        if isinstance(c, sp.Symbol):
            return f"{self._print(c)} != 0.0"
        return self._print(c)

    def _print_Piecewise(self, expr):
        if expr.args[-1].cond != True:  # noqa: E712 (SymPy's true)
            raise ValueError(f"Piecewise without a default (expr, True) branch: {expr}")
        pairs = [f"(({self._truth(c)}) ? (\n{self._print(e)}\n)\n" for e, c in expr.args[:-1]]
        return ": ".join(pairs) + f": (\n{self._print(expr.args[-1].expr)}\n)" + ")" * len(pairs)

    def _truth_arg(self, c, prec):
        return f"({self._truth(c)})" if isinstance(c, sp.Symbol) else self.parenthesize(c, prec)

    def _print_Not(self, expr):
        return "!" + self._truth_arg(expr.args[0], precedence(expr))

    def _print_And(self, expr):
        return " && ".join(self._truth_arg(a, precedence(expr)) for a in sorted(expr.args, key=sp.default_sort_key))

    def _print_Or(self, expr):
        return " || ".join(self._truth_arg(a, precedence(expr)) for a in sorted(expr.args, key=sp.default_sort_key))

    def _print_Rational(self, expr):
        p, q = int(expr.p), int(expr.q)
        if q == 1:
            return f"{p}.0"
        if q & (q - 1) == 0 and q <= 1024 and abs(p) < 2**20:  # dyadic: an exact, short decimal literal
            return repr(p / q)
        return f"({p}.0/{q}.0)"

    def _print_Integer(self, expr):
        return f"{int(expr)}.0"

    def _print_Zero(self, expr):
        return "0.0"

    def _print_One(self, expr):
        return "1.0"

    def _print_NegativeOne(self, expr):
        return "-1.0"

    def _print_Half(self, expr):
        return "0.5"

    def _print_Float(self, expr):
        raise ValueError(f"floating-point literal {expr} in a model equation: use a parameter or a Rational")


class _VecPrinter(_Printer):
    """Lane-group code on detail::v4d: arithmetic as for doubles (scalars broadcast), square roots
    and exponentials through detail::v4_sqrt and detail::v4_exp; any other function is refused."""

    _sqrt = "detail::v4_sqrt"

    def _print_exp(self, expr):
        return f"detail::v4_exp({self._print(expr.args[0])})"

    def doprint(self, expr, assign_to=None):
        text = super().doprint(expr, assign_to)
        if "std::" in text:
            raise ValueError(f"lane groups support + - * / and square roots only, not in {text}")
        return text


_PR = _Printer()
_VPR = _VecPrinter()


def cxx(expr):
    return _PR.doprint(expr)


def vcxx(expr):
    """C++ for a lane group's expression on detail::v4d values."""
    return _VPR.doprint(expr)


def _cstr(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ") + '"'


def _num(v):
    r = repr(float(v))
    return r if ("e" in r or "." in r or "inf" in r or "nan" in r) else r + ".0"


def _bound(v):
    """A range end in C++: kInfinity (vmsim_model.h) for the infinite ones."""
    if v == float("inf"):
        return "kInfinity"
    if v == float("-inf"):
        return "-kInfinity"
    return _num(v)


def _bool(b):
    return "true" if b else "false"


def banner(model_or_none, comment="//"):
    lines = ["-" * 96, "GENERATED FILE: do NOT modify by hand.", f"Generator: {GENERATOR}"]
    if model_or_none is not None:
        lines.append("Sources:   " + ", ".join(model_or_none.source_files))
    lines.append("Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)")
    lines.append("-" * 96)
    return "\n".join(f"{comment} {l}".rstrip() for l in lines) + "\n"


# --- straight-line code with CSE ---------------------------------------------------------------

class _Hoist:
    """Moves parameter-only subexpressions (cos of a linkage angle, a valve coefficient, a static
    load) out of the per-call code into derived parameters, computed once by update_derived()
    when the parameters change, as Embedded Coder does for tunable parameters' expressions."""

    def __init__(self, model):
        self.params = {p.symbol for p in model.params}
        self.items = []  # (symbol, expression)
        self._map = {}
        # lets of parameters only (a static load, a spring's preload) are inlined, so that they
        # become derived parameters too instead of being recomputed in every call
        self.inline = {}
        for sym, e, _, _ in model.lets:
            e = e.xreplace(self.inline)
            if e.free_symbols <= self.params:
                self.inline[sym] = e

    def _cheap(self, e):
        if e.is_Atom:
            return True
        if isinstance(e, sp.Mul) and len(e.args) == 2 and any(a.is_number for a in e.args):
            return all(a.is_Atom for a in e.args)
        return False

    def _sym(self, e):
        if e not in self._map:
            sym = sp.Symbol(f"derived{len(self.items)}", real=True)
            self._map[e] = sym
            self.items.append((sym, e))
        return self._map[e]

    def __call__(self, e):
        if isinstance(e, sp.Basic) and self.inline:
            e = e.xreplace(self.inline)
        return self._h(e)

    def _h(self, e):
        if not isinstance(e, sp.Expr) and not isinstance(e, (sp.logic.boolalg.Boolean, sp.core.relational.Relational)):
            return e
        if getattr(e, "is_Atom", False) or not e.args:
            return e
        if isinstance(e, sp.Piecewise):
            return sp.Piecewise(*[(self._h(ex), self._h(c)) for ex, c in e.args])
        fs = e.free_symbols
        if not fs:
            return e
        if fs <= self.params:
            return e if self._cheap(e) else self._sym(e)
        if isinstance(e, (sp.Add, sp.Mul)):
            pargs = [a for a in e.args if a.free_symbols and a.free_symbols <= self.params]
            rest = [self._h(a) for a in e.args if a not in pargs]
            if len(pargs) >= 2:
                rest.append(self._h(e.func(*pargs)))
            else:
                rest += [self._h(a) for a in pargs]
            return e.func(*rest)
        return e.func(*[self._h(a) for a in e.args])


def _reach(start, reads):
    """Every symbol reachable from `start`, where reads(sym) gives the symbols sym reads."""
    seen, stack = set(), list(start)
    while stack:
        sym = stack.pop()
        if sym not in seen:
            seen.add(sym)
            stack.extend(reads(sym))
    return seen


class _LetView:
    """The model's lets and lane groups as the emitter sees them: parameter-only parts hoisted,
    and the lane groups' per-lane lets left to the groups' vector code."""

    def __init__(self, model, hoist):
        lane_lets = {s for g in model.lane_groups for _, _, syms, _, _ in g.outs for s in syms}
        self.lets = [(sym, hoist(e), u, c) for sym, e, u, c in model.lets if sym not in lane_lets]
        self.groups = [_LaneCode(g, hoist) for g in model.lane_groups]


class _LaneCode:
    """One lane group's vector code: its inputs packed into detail::v4d values, its lets computed
    once for all lanes (common subexpressions shared), each lane's result read out by name."""

    def __init__(self, g, hoist):
        self.name = g.name
        self.lanes = g.lanes
        self.lane_names = g.lane_names
        self.inputs = [(sym, [hoist(a) for a in atoms]) for sym, atoms in g.inputs]
        self.outs = [(sym, hoist(e), syms, u, c) for sym, e, syms, u, c in g.outs]
        self.lane_of = {}  # per-lane let symbol -> (generic symbol, lane index, unit, comment)
        for sym, _, syms, u, c in self.outs:
            for i, ls in enumerate(syms):
                self.lane_of[ls] = (sym, i, u, c.format(lane=self.lanes[i], lane_name=self.lane_names[i]))
        self._code = None

    def _cse(self):
        if self._code is None:
            exprs = [e for _, e, _, _, _ in self.outs]
            repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols(f"{self.name}_t"), order="canonical")
            defs = dict(repl)
            defs.update({sym: e for (sym, _, _, _, _), e in zip(self.outs, reduced)})
            self._code = defs
        return self._code

    def deps(self, needed):
        """(symbols outside the group that the generic lets `needed` read, directly or through the
        group's inputs; every symbol the group's code for them uses)."""
        defs = self._cse()
        inputs = dict(self.inputs)

        def reads(sym):
            if sym in defs:
                return defs[sym].free_symbols
            if sym in inputs:
                return set().union(*(sp.sympify(a).free_symbols for a in inputs[sym]))
            return ()

        used = _reach(needed, reads)
        return {sym for sym in used if sym not in defs and sym not in inputs}, used

    def lines(self, needed, indent):
        """The vector code for the generic lets `needed`, in dependency order."""
        defs = self._cse()
        _, used = self.deps(needed)
        notes = {sym: (u, c) for sym, _, _, u, c in self.outs}
        n = len(self.lanes)
        pad = "" if n == 4 else f", lane {self.lanes[0]} repeated to fill the vector"
        lines = [f"{indent}// lane group {self.name}: {', '.join(self.lanes)} computed together (detail::v4d{pad})"]
        for sym, atoms in self.inputs:
            if sym in used:
                vals = [cxx(a) for a in atoms] + [cxx(atoms[0])] * (4 - n)
                lines.append(f"{indent}const detail::v4d {sym.name} = {{{', '.join(vals)}}};")
        done = {sym for sym, _ in self.inputs}
        vector = set(done)  # values that differ per lane; the rest are the same in every lane
        outs = {sym for sym, _, _, _, _ in self.outs}
        order = list(defs)  # CSE temporaries first (in their order), then the lets

        def emit(sym):
            stack = [(sym, False)]
            while stack:
                s, expanded = stack.pop()
                if s in done or s not in defs:
                    continue
                if expanded:
                    done.add(s)
                    u, c = notes.get(s, ("", ""))
                    note = " ".join(x for x in (f"[{u}]" if u else "", c.format(lane="*", lane_name="each lane"))
                                    if x)
                    if defs[s].free_symbols & vector:
                        vector.add(s)
                        decl = f"const detail::v4d {s.name} = {vcxx(defs[s])};"
                    elif s in outs:  # the same in every lane, still read out per lane
                        vector.add(s)
                        decl = f"const detail::v4d {s.name} = detail::v4d{{}} + ({cxx(defs[s])});"
                    else:
                        decl = f"const double {s.name} = {cxx(defs[s])};"
                    lines.append(f"{indent}{decl}" + (f"  // {note}" if note else ""))
                    continue
                stack.append((s, True))
                for d in sorted(defs[s].free_symbols, key=lambda d: (order.index(d) if d in defs else -1, d.name),
                                reverse=True):
                    stack.append((d, False))

        for sym, _, _, _, _ in self.outs:
            if sym in used:
                emit(sym)
        return lines


class _Block:
    """Emits `const double` definitions for a list of target expressions, sharing subexpressions.

    lets are named intermediates of the model (atoms for the CSE, emitted under their names);
    everything reachable from the targets is emitted once, in dependency order.
    """

    def __init__(self, model, loads):
        self.model = model
        self.loads = loads  # symbol -> C++ source expression (e.g. "x[3]")

    PHASE_MARK = "//@@ second phase @@"  # ends in no identifier: _batch_trig passes it through

    def build(self, targets, indent="  ", split=None):
        """(lines, reduced targets). With split, the lines that targets[split:] need beyond those of
        targets[:split] come after a line PHASE_MARK (see build_phases)."""
        lets = self.model.lets
        let_syms = [s for s, _, _, _ in lets]
        exprs = [e for _, e, _, _ in lets] + list(targets)
        repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("cse"), order="canonical")
        let_val = dict(zip(let_syms, reduced[: len(lets)]))
        let_info = {s: (u, c) for s, _, u, c in lets}
        tmp_val = dict(repl)
        tmp_order = {s: i for i, (s, _) in enumerate(repl)}
        out_exprs = reduced[len(lets):]
        lines = []
        done = set()
        groups = getattr(self.model, "groups", [])
        lane_at = {ls: (gi, info) for gi, g in enumerate(groups) for ls, info in g.lane_of.items()}

        # the lane groups' lets that the targets need, through any chain of lets
        def reads(sym):
            if sym in lane_at:
                gi, (gsym, _, _, _) = lane_at[sym]
                return groups[gi].deps([gsym])[0]
            val = tmp_val.get(sym, let_val.get(sym))
            return val.free_symbols if val is not None else ()

        needed = [set() for _ in groups]
        for sym in _reach([d for e in out_exprs for d in e.free_symbols], reads):
            if sym in lane_at:
                gi, (gsym, _, _, _) = lane_at[sym]
                needed[gi].add(gsym)

        def dep_syms(e):
            return sorted(e.free_symbols, key=lambda s: s.name)

        def emit(sym):
            # iterative DFS: dependencies before the symbol, deterministic (sorted) order
            stack = [(sym, False)]
            while stack:
                s, expanded = stack.pop()
                if s in done:
                    continue
                if isinstance(s, int):  # a lane group's vector code, after everything it reads
                    if expanded:
                        done.add(s)
                        lines.extend(groups[s].lines(needed[s], indent))
                        continue
                    stack.append((s, True))
                    ext = sorted(groups[s].deps(needed[s])[0] - done, key=lambda d: (tmp_order.get(d, -1), d.name))
                    for d in reversed(ext):
                        stack.append((d, False))
                    continue
                if s in lane_at:
                    gi, (gsym, lane, u, c) = lane_at[s]
                    if expanded:
                        done.add(s)
                        note = " ".join(x for x in (f"[{u}]" if u else "", c) if x)
                        lines.append(f"{indent}const double {s.name} = {gsym.name}[{lane}];" +
                                     (f"  // {note}" if note else ""))
                        continue
                    stack.append((s, True))
                    stack.append((gi, False))
                    continue
                if s in self.loads:
                    done.add(s)
                    lines.append(f"{indent}const double {s.name} = {self.loads[s]};")
                    continue
                if s in tmp_val:
                    val = tmp_val[s]
                elif s in let_val:
                    val = let_val[s]
                else:
                    continue  # t and other function arguments
                if expanded:
                    done.add(s)
                    if s in let_val:
                        u, c = let_info[s]
                        note = "  // " + " ".join(x for x in (f"[{u}]" if u else "", c) if x)
                        lines.append(f"{indent}const double {s.name} = {cxx(val)};" + (note if note.strip() != "//" else ""))
                    else:
                        lines.append(f"{indent}const double {s.name} = {cxx(val)};")
                    continue
                stack.append((s, True))
                deps = [d for d in dep_syms(val) if d not in done]
                # push in reverse so the first dependency (by CSE order, then name) is emitted first
                deps.sort(key=lambda d: (tmp_order.get(d, -1), d.name))
                for d in reversed(deps):
                    stack.append((d, False))

        for t, e in enumerate(out_exprs):
            if t == split:
                lines.append(self.PHASE_MARK)
            for d in sorted(e.free_symbols, key=lambda d: (tmp_order.get(d, -1), d.name)):
                emit(d)
        return self._batch_trig(lines, tmp_val, let_val, indent, out_exprs), out_exprs

    def build_phases(self, first, second, indent="  "):
        """Two lists of targets with their subexpressions shared: (lines of the first, reduced first,
        further lines of the second, reduced second). Code between the two phases (a solve) may
        write what the second phase loads."""
        lines, outs = self.build(list(first) + list(second), indent, split=len(first))
        cut = lines.index(self.PHASE_MARK)
        return lines[:cut], outs[:len(first)], lines[cut + 1:], outs[len(first):]

    def _batch_trig(self, lines, tmp_val, let_val, indent, out_exprs):
        """Sines and cosines of states, computed together at the top, four lanes at a time.

        glibc's scalar sin/cos take about a hundred instructions each; the angles of a vehicle and an
        arm (attitude, axle rolls, joints) are known at entry, so one vector call per four angles
        (detail::sin_cos in vmsim_model.h) replaces nine scalar calls in the coupled plant.
        """
        trig = {}  # emitted symbol name -> (function, angle symbol)
        for table in (tmp_val, let_val):
            for sym, val in table.items():
                if isinstance(val, (sp.sin, sp.cos)) and val.args[0] in self.loads and \
                        self.loads[val.args[0]].startswith("x["):
                    trig[sym.name] = ("sin" if isinstance(val, sp.sin) else "cos", val.args[0])
        used, out = [], []
        for line in lines:
            name = line.split(" = ", 1)[0].split()[-1]
            if name in trig:
                fn, a = trig[name]
                if a not in used:
                    used.append(a)
                out.append((line, name, fn, a))
            else:
                out.append((line, None, None, None))
        if len(used) < 2:
            return lines
        lanes = -(-len(used) // 4) * 4
        slot = {a: i for i, a in enumerate(used)}
        args = [self.loads[a] for a in used] + ["0.0"] * (lanes - len(used))
        head = [f"{indent}// sines and cosines of the {len(used)} angles, four at a time (vmsim_model.h: detail::sin_cos)",
                f"{indent}alignas(32) const double trig_arg[{lanes}] = {{{', '.join(args)}}};",
                f"{indent}alignas(32) double trig_sin[{lanes}];",
                f"{indent}alignas(32) double trig_cos[{lanes}];",
                f"{indent}detail::sin_cos<{lanes}>(trig_arg, trig_sin, trig_cos);"]
        body = []
        for line, name, fn, a in out:
            if name is None:
                body.append(line)
            else:
                note = line.split(";", 1)[1] if ";" in line else ""
                body.append(f"{indent}const double {name} = trig_{fn}[{slot[a]}];{note}")
        # an angle read only for its sine and cosine is no longer needed as a variable
        in_outs = set().union(*(e.free_symbols for e in out_exprs)) if out_exprs else set()
        for a in used:
            if a in in_outs:
                continue
            decl = f"{indent}const double {a.name} = {self.loads[a]};"
            pat = re.compile(rf"\b{re.escape(a.name)}\b")
            if decl in body and not any(pat.search(b) for b in body if b != decl):
                body.remove(decl)
        return head + body


def _sparse_ldlt_solve(k, entries, rhs):
    """Straight-line LDL^T solve of M acc = rhs for a symmetric positive definite k x k matrix
    whose structurally non-zero lower-triangle entries are entries[(i, j)] (i >= j, C++ source).

    Eliminates the last generalised coordinate first: for a kinematic tree numbered parents-first
    this is Featherstone's LTL order, which creates no fill-in outside the ancestors of each joint
    (the floating base block is dense). Structural zeros are never touched.
    """
    lines = [f"  // LDL^T solve of the {k} x {k} mass matrix, leaves first (no fill-in outside the tree's ancestors)"]
    key = lambda i, j: (max(i, j), min(i, j))
    a = {}
    for (i, j), src in sorted(entries.items()):
        lines.append(f"  double mm{i}_{j} = {src};")
        a[key(i, j)] = f"mm{i}_{j}"
    for i in range(k):
        if (i, i) not in a:
            raise ValueError(f"mass matrix diagonal entry {i} is structurally zero")
        lines.append(f"  double acc{i} = {rhs[i]};")
    seq = list(reversed(range(k)))
    pos = {v: t for t, v in enumerate(seq)}
    nbrs = {}
    for step, kk in enumerate(seq):
        later = [i for i in seq[step + 1:] if key(i, kk) in a]
        nbrs[kk] = later
        lines.append(f"  const double inv_d{kk} = 1.0 / mm{kk}_{kk};")
        for i in later:
            lines.append(f"  const double l{i}_{kk} = {a[key(i, kk)]} * inv_d{kk};")
        for i in later:
            for j in later:
                if pos[j] > pos[i]:
                    continue
                kij = key(i, j)
                upd = f"l{i}_{kk} * {a[key(j, kk)]}"
                if i == j == later[0]:
                    # the next pivot: its square times 1/d runs alongside the division, so the
                    # chain of pivots waits for one multiply-add per step, not two
                    upd = f"({a[key(i, kk)]} * {a[key(i, kk)]}) * inv_d{kk}"
                if kij in a:
                    lines.append(f"  {a[kij]} -= {upd};")
                else:
                    name = f"mm{kij[0]}_{kij[1]}"
                    lines.append(f"  double {name} = -({upd});  // fill-in")
                    a[kij] = name
    for kk in seq:  # forward substitution
        for i in nbrs[kk]:
            lines.append(f"  acc{i} -= l{i}_{kk} * acc{kk};")
    for kk in seq:
        lines.append(f"  acc{kk} *= inv_d{kk};")
    # back substitution, root first; each unknown subtracts its ancestors' terms oldest first, so
    # that only one multiply-add waits for its parent, the unknown solved just before it
    for kk in reversed(seq):
        for i in reversed(nbrs[kk]):
            lines.append(f"  acc{kk} -= l{i}_{kk} * acc{i};")
    return lines



def _rk_body(solver, real, suffix, load="{}"):
    """The body of step{suffix}(t, x, u, p, y): the fixed-step Runge-Kutta method `solver` on
    derivatives{suffix}, the stages held as `real` values, each array element read as `load`."""
    A, bt, c = TABLEAUS[solver]
    st = len(bt)
    lines = ["  const double h = kBakedStep_s;", f"  {real} k[{st}][kNumStates];"]
    if st > 1:
        lines.append(f"  {real} xs[kNumStates];")
    for i in range(st):
        if i == 0:
            lines += [f"  derivatives{suffix}(t, x, u, p, k[0]);",
                      "  // outputs at t from the first stage's derivatives (no second evaluation)",
                      f"  if (y != nullptr) outputs_dx{suffix}(t, x, u, p, k[0], y);"]
            continue
        terms = " + ".join(f"{cxx(sp.sympify(a))} * {load.format(f'k[{j}][i]')}" for j, a in enumerate(A[i - 1]) if a != 0)
        lines.append(f"  for (int i = 0; i < kNumStates; ++i) xs[i] = {load.format('x[i]')} + h * ({terms});")
        lines.append(f"  derivatives{suffix}(t + {cxx(sp.sympify(c[i]))} * h, xs, u, p, k[{i}]);")
    terms = " + ".join(f"{cxx(sp.sympify(bb))} * {load.format(f'k[{j}][i]')}" for j, bb in enumerate(bt) if bb != 0)
    lines.append(f"  for (int i = 0; i < kNumStates; ++i) x[i] = {load.format('x[i]')} + h * ({terms});")
    return lines


# The batched forms are the scalar functions' code with every per-call double a detail::v4d (one
# lane per instance) and every lane group's detail::v4d a detail::v4x4 (vmsim_lanes.h): the same
# operations in the same order, lane by lane, so each instance's results equal the scalar ones.
_BATCH_SUBS = [
    (re.compile(r"^(\s*)(alignas\(32\) )?(const )?double "), r"\1\2\3Real "),
    (re.compile(r"\bconst detail::v4d "), "const Lanes "),
    (re.compile(r"\bdetail::v4d\{\}"), "Lanes{}"),
    (re.compile(r"\bstd::(sqrt|max|min|asinh|atan|sin|cos|exp)\("), r"detail::\1("),
]


def _to_batch(lines):
    """The batched form of scalar function-body lines (see _BATCH_SUBS); refuses a line it cannot map."""
    out = []
    for line in lines:
        for pat, rep in _BATCH_SUBS:
            line = pat.sub(rep, line)
        # a constant (a number, M_PI ...) defined or written: the same in every instance
        line = re.sub(r"^(\s*(?:const Real \w+|\w+\[\d+\]) = )((?:[-+0-9.e()/* ]|\bM_[A-Z0-9_]+\b)+)(;.*)$",
                      r"\1detail::bc(\2)\3", line)
        if "trig_arg[" in line:  # the padding lanes of the angles' array
            line = re.sub(r"(?<=[{ ])0\.0(?=[,}])", "Real{}", line)
        code = line.split("//", 1)[0]
        if re.search(r"\bdouble\b|detail::v4d\b|\bstd::|\?", code):
            text = " ".join(line.split())
            raise ValueError(f"no batched form for the generated line: {text[:160]}{' ...' if len(text) > 160 else ''}")
        out.append(line)
    return out


def _loads(model, arrays):
    loads = {}
    for arr, sigs in arrays:
        for i, s in enumerate(sigs):
            loads[s.symbol] = f"{arr}[{i}]"
    return loads


def _struct(name, doc, sigs, default_attr=None, extra_doc=None, derived=0):
    lines = [f"/// {doc}", f"struct {name} {{"]
    for s in sigs:
        d = _num(getattr(s, default_attr)) if default_attr else "0.0"
        note = s.description
        if extra_doc:
            note += extra_doc(s)
        lines.append(f"  double {s.name} = {d};  ///< [{s.unit}] {note}")
    if derived:
        lines.append(f"  /// Derived from the values above by update_derived() (initialize() calls it): not parameters.")
        lines.append(f"  double derived[{derived}] = {{}};")
    lines.append("};")
    lines.append(f"static_assert(sizeof({name}) == {len(sigs) + derived} * sizeof(double) || {len(sigs) + derived} == 0);")
    return lines


def _sig_table(cname, sigs, params=False):
    if not sigs:
        return [f"constexpr {'ParamInfo' if params else 'SignalInfo'}* {cname} = nullptr;"]
    typ = "ParamInfo" if params else "SignalInfo"
    lines = [f"constexpr {typ} {cname}[] = {{"]
    for s in sigs:
        if params:
            r = s.range
            lines.append(f"    {{{_cstr(s.name)}, {_cstr(s.unit)}, {_cstr(s.description)}, {_cstr(s.source)}, {_num(s.default)},")
            lines.append(f"     {_bound(r.lo)}, {_bound(r.hi)}, {_bool(r.lo_open)}, {_bool(r.hi_open)}}},  // {r.text()}")
        else:
            lines.append(f"    {{{_cstr(s.name)}, {_cstr(s.unit)}, {_cstr(s.description)}}},")
    lines.append("};")
    return lines


def _mech_solve(model, outs, lower, k, mstates, idx, target="dx"):
    mm = outs[: len(lower)]
    rr = outs[len(lower): len(lower) + k]
    entries = {(i, j): cxx(e) for (i, j), e in zip(lower, mm) if e != 0}
    lines = _sparse_ldlt_solve(k, entries, [cxx(e) for e in rr])
    for i, s in enumerate(mstates):
        lines.append(f"  {target}[{idx[s]}] = acc{i};  // d/dt {s.name}")
    return lines, outs[len(lower) + k:]


def emit_model(model):
    model.validate()
    discrete = model.kind == "discrete"
    n, ni, no, npar = len(model.states), len(model.inputs), len(model.outputs), len(model.params)
    ns = f"vmsim::gen::{model.name}"
    arrays = [("x", model.states), ("u", model.inputs), ("p", model.params)]
    loads = _loads(model, arrays)
    idx = {s.symbol: i for i, s in enumerate(model.states)}
    order = [s.symbol for s in model.states if s.symbol in model.ders]
    hoist = _Hoist(model)
    view = _LetView(model, hoist)

    def with_derived(ld):
        """Loads of the derived parameters found so far: they follow the tunable ones in p."""
        for i, (sym, _) in enumerate(hoist.items):
            ld[sym] = f"p[{npar + i}]"
        return ld

    # ---- derivatives (continuous) or the state update (discrete)
    targets, lower, k, mstates = [], [], 0, []
    if model.mech:
        M, rhs, mstates = model.mech
        k = len(mstates)
        lower = [(i, j) for i in range(k) for j in range(i + 1)]
        targets += [M[i, j] for i, j in lower] + list(rhs)
    targets += [model.ders[s] for s in order]
    targets = [hoist(e) for e in targets]
    arr = "xn" if discrete else "dx"
    what = "next" if discrete else "d/dt"

    def state_writes(outs):
        """From the reduced targets: the mass matrix's solve, then the writes of every derivative."""
        mech, rest = _mech_solve(model, outs, lower, k, mstates, idx) if model.mech else ([], outs)
        return mech + [f"  {arr}[{idx[s]}] = {cxx(e)};  // {what} {s.name}" for s, e in zip(order, rest)]

    def output_writes(outs):
        return [f"  y[{i}] = {cxx(e)};  // {o.name}" for i, (o, e) in enumerate(zip(model.outputs, outs))]

    body, outs = _Block(view, with_derived(loads)).build(targets)
    der_lines = state_writes(outs)

    # ---- outputs
    dots = sorted({d for o in model.outputs for d in o.expr.free_symbols if d.name.startswith("d_")},
                  key=lambda d: d.name)
    out_loads = dict(loads)
    for s in model.states:
        d = model._dot.get(s.symbol)
        if d in dots:
            out_loads[d] = f"dx[{idx[s.symbol]}]"
    out_targets = [hoist(o.expr) for o in model.outputs]
    obody, oouts = _Block(view, with_derived(out_loads)).build(out_targets)
    out_lines = output_writes(oouts)
    # outputs that need the derivatives: one function computes both, sharing their subexpressions
    # (the kinematics, forces and pressures of the derivatives are most of what the outputs read)
    both_lines = []
    if not discrete and dots:
        b1, bo1, b2, bo2 = _Block(view, with_derived(dict(out_loads))).build_phases(targets, out_targets)
        both_lines = (["  // the derivatives, then the outputs that read them, in one block of shared subexpressions",
                       "  double dx[kNumStates];"] + b1 + state_writes(bo1) + b2 + output_writes(bo2))

    # ---- the batched forms (continuous models whose every line has one)
    batch_cpp, batch_why = None, ""
    if not discrete:
        try:
            batch_cpp = _batch_source(model, ns, body + der_lines, obody + out_lines, both_lines, bool(dots))
        except ValueError as e:
            batch_why = " ".join(str(e).split())
    model.batch_forms = batch_cpp is not None
    model.batch_why = batch_why

    # ---- initial states
    par_loads = _loads(model, [("p", model.params)])
    init_exprs = [model.initial[s.symbol] for s in model.states]
    ibody, iouts = _Block(_NoLets(model), par_loads).build(init_exprs)
    init_lines = [f"  x[{i}] = {cxx(e)};  // {s.name}" for i, (s, e) in enumerate(zip(model.states, iouts))]

    # ---- rigid-body functions (for cross-checks against an independent engine)
    rb_decl, rb_def = [], []
    if model.rigid_bias is not None and model.mech:
        M, _, mstates = model.mech
        bias = model.rigid_bias
        full = [hoist(M[i, j]) for i in range(k) for j in range(k)]
        mb, mo = _Block(view, with_derived(dict(loads))).build(full)
        bias_h = [hoist(e) for e in bias]
        bb, bo = _Block(view, with_derived(dict(loads))).build(bias_h)
        rb_decl = [f"/// The {k} x {k} mass matrix M(q) (row-major) of the rigid-body tree, generalised velocities",
                   "/// in state order of the mechanics (floating base: body-frame twist [omega; v]).",
                   "void mass_matrix_raw(double t, const double* x, const double* u, const double* p, double* M) noexcept;",
                   "/// Rigid-body bias C(q, u): gravity and velocity products, no applied forces (M u_dot = tau - C).",
                   "void rigid_bias_raw(double t, const double* x, const double* u, const double* p, double* c) noexcept;",
                   f"inline constexpr int kNumDof = {k};"]
        if model.rigid_wrench is not None:
            wname, wrench, ud = model.rigid_wrench
            wl = with_derived(dict(loads))
            for i, sym in enumerate(ud):
                wl[sym] = f"ud[{i}]"
            wb, wo = _Block(view, wl).build([hoist(e) for e in wrench])
            rb_decl += [f"/// Wrench [moment; force] the parent exerts on body '{wname}' through its joint, in the body's",
                        "/// coordinates at its origin, for generalised accelerations ud (gravity and inertia; applied",
                        "/// forces of the subtree included).",
                        f"void {wname}_wrench_raw(double t, const double* x, const double* u, const double* p, const double* ud,",
                        "                      double* w) noexcept;"]
            rb_wrench = ([f"void {wname}_wrench_raw(double t, const double* x, const double* u, const double* p, const double* ud,",
                          "                      double* w) noexcept {", "  (void)t;", "  (void)u;", "  (void)ud;"] + wb +
                         [f"  w[{i}] = {cxx(e)};" for i, e in enumerate(wo)] + ["}", ""])
        else:
            rb_wrench = []
        rb_def = rb_wrench + (["void mass_matrix_raw(double t, const double* x, const double* u, const double* p, double* M) noexcept {",
                   "  (void)t;", "  (void)u;"] + mb + [f"  M[{i}] = {cxx(e)};" for i, e in enumerate(mo)] + ["}", "",
                  "void rigid_bias_raw(double t, const double* x, const double* u, const double* p, double* c) noexcept {",
                   "  (void)t;", "  (void)u;"] + bb + [f"  c[{i}] = {cxx(e)};" for i, e in enumerate(bo)] + ["}", ""])

    # ---- derived parameters
    nder = len(hoist.items)
    dbody, douts = _Block(_NoLets(model), _loads(model, [("p", model.params)])).build([e for _, e in hoist.items])
    derived_lines = [f"  p[{npar + i}] = {cxx(e)};  // {sym.name}" for i, ((sym, _), e) in enumerate(zip(hoist.items, douts))]

    # ---- header
    kind_doc = (f"a discrete model sampled every {model.sample_time_s} s" if discrete else
                f"a continuous model; fixed step of the solver baked into step() ({model.solver})")
    h = [banner(model), "#pragma once", "", "#include <cstdint>", "", '#include "vmsim_model.h"', "",
         f"/// {model.description}", f"namespace {ns} {{", "",
         f"inline constexpr int kNumStates = {n};", f"inline constexpr int kNumInputs = {ni};",
         f"inline constexpr int kNumOutputs = {no};", f"inline constexpr int kNumParams = {npar};",
         "/// Doubles in Params: the parameters, then the derived values update_derived() computes from them.",
         f"inline constexpr int kNumParamSlots = {npar + nder};",
         f"/// Base step: {kind_doc}, as Embedded Coder bakes one in.",
         f"inline constexpr double kBakedStep_s = {_num(model.sample_time_s if discrete else model.step_s)};",
         f"inline constexpr const char* kBakedSolver = {_cstr('discrete' if discrete else model.solver)};", ""]
    h += _struct("States", ("Discrete states (Embedded Coder: DW_model_T)." if discrete else
                            "Continuous states (Embedded Coder: X_model_T)."), model.states)
    h += [""] + _struct("Inputs", "Root inputs with their defaults (Embedded Coder: ExtU_model_T).", model.inputs, "default")
    h += [""] + _struct("Outputs", "Root outputs (Embedded Coder: ExtY_model_T).", model.outputs)
    h += [""] + _struct("Params", "Tunable parameters with the defaults of the parameter file (Embedded Coder: P_model_T).",
                        model.params, "default", lambda s: f" ({s.source})", derived=nder)
    h += ["", "/// One model instance (Embedded Coder: RT_MODEL_model_T) with its data and model time.",
          "struct Model {", "  Params P;", "  States X;", "  Inputs U;", "  Outputs Y;",
          "  double t_s = 0.0;              ///< [s] model time (tick * kBakedStep_s)",
          "  std::uint64_t tick = 0;        ///< base-rate steps taken by step()",
          "  const char* error_status = nullptr;  ///< non-null after a non-finite state in step()",
          "};", "",
          "/// Derived values of P (P.derived) from its parameters: call after changing P (initialize() does).",
          "void update_derived(Model& m) noexcept;",
          "/// Derived values, then the states to their initial values (from P), time to 0, outputs at t = 0.",
          "void initialize(Model& m) noexcept;",
          "/// Outputs Y from X, U and P at the current time.",
          "void outputs(Model& m) noexcept;"]
    if discrete:
        h += ["/// States to their next values from X, U and P (the discrete update).",
              "void update(Model& m) noexcept;",
              "/// One sample: outputs from the current states, then the update; time advances by kBakedStep_s.",
              "void step(Model& m) noexcept;"]
    else:
        h += ["/// State derivatives at the current X, U, P and time.",
              "void derivatives(const Model& m, States& dX) noexcept;",
              f"/// One base step with the baked-in {model.solver} at kBakedStep_s: outputs at t, then the states",
              "/// advance to t + h with U held. Sets error_status and stops advancing when a state turns non-finite.",
              "/// It is step_raw() on a copy of the states.",
              "void step(Model& m) noexcept;"]
    h += ["/// Nothing to release; present for the Embedded Coder life cycle.",
          "void terminate(Model& m) noexcept;", "",
          "/// Array forms (states, inputs, parameters as double arrays in declaration order), for the runtime.",
          "/// p holds kNumParamSlots values: the parameters, then the derived values update_derived_raw() writes.",
          "void update_derived_raw(double* p) noexcept;",
          "void initial_states_raw(const double* p, double* x) noexcept;"]
    h += (["void update_raw(double t, const double* x, const double* u, const double* p, double* xn) noexcept;"]
          if discrete else
          ["void derivatives_raw(double t, const double* x, const double* u, const double* p, double* dx) noexcept;"])
    h += ["void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept;"]
    if not discrete:
        h += ["/// Outputs when the derivatives dx at (t, x, u) are at hand (saves evaluating them again).",
              "void outputs_dx_raw(double t, const double* x, const double* u, const double* p, const double* dx,",
              "                    double* y) noexcept;",
              f"/// One base step of kBakedStep_s with the baked-in {model.solver}: y (unless nullptr) the outputs at",
              "/// (t, x) from the first stage's derivatives, then x advanced in place to t + kBakedStep_s with u",
              "/// held. Non-finite states are left in x for the caller to diagnose.",
              "void step_raw(double t, double* x, const double* u, const double* p, double* y) noexcept;",
              "/// The Jacobians of derivatives_raw at (t, x, u) (<model>_jacobian.cpp): jx[r * kNumStates + c] =",
              "/// d dx_r / d x_c, ju[r * kNumInputs + k] = d dx_r / d u_k; unless jyx is null, those of the",
              "/// outputs too: jyx[o * kNumStates + c] = d y_o / d x_c, jyu[o * kNumInputs + k] = d y_o / d u_k.",
              "/// Zero where structurally zero.",
              "void jacobian_raw(double t, const double* x, const double* u, const double* p, double* jx,",
              "                  double* ju, double* jyx, double* jyu) noexcept;",
              "/// The entries jacobian_raw() writes, row by row (<model>_jacobian.cpp).",
              "extern const JacobianPattern kJacobianPattern;"]
    if batch_cpp is None and not discrete:
        h += ["", f"/// No batched forms (ModelInfo::step_batch4 ... are null): {batch_why}"]
    elif not discrete:
        h += ["",
              "/// Batched forms: four independent instances at once, one per vector lane (AVX2; without it",
              "/// the compiler's scalar code for the same lanes). Each array holds four doubles per element,",
              "/// instance-minor: x4[4 * i + k] is state i of instance k, likewise u4, p4 (kNumParamSlots",
              "/// elements, update_derived_raw() run per instance), dx4 and y4. Each instance's results equal",
              "/// those of the scalar forms above bit for bit: the same operations in the same order.",
              "void derivatives_batch4(double t, const double* x4, const double* u4, const double* p4, double* dx4) noexcept;",
              "void outputs_batch4(double t, const double* x4, const double* u4, const double* p4, double* y4) noexcept;",
              "void outputs_dx_batch4(double t, const double* x4, const double* u4, const double* p4, const double* dx4,",
              "                       double* y4) noexcept;",
              "void step_batch4(double t, double* x4, const double* u4, const double* p4, double* y4) noexcept;"]
    h += [""]
    h += rb_decl + ([""] if rb_decl else [])
    h += ["/// Names, units and descriptions of every signal and parameter, and the entry points.",
          "const ModelInfo& info() noexcept;", "", f"}}  // namespace {ns}", ""]

    # ---- source
    if discrete:
        step_lines = ["void update(Model& m) noexcept {",
                      "  double xn[kNumStates > 0 ? kNumStates : 1];",
                      "  update_raw(m.t_s, reinterpret_cast<const double*>(&m.X), reinterpret_cast<const double*>(&m.U),",
                      "             reinterpret_cast<const double*>(&m.P), xn);",
                      "  double* x = reinterpret_cast<double*>(&m.X);",
                      "  for (int i = 0; i < kNumStates; ++i) {",
                      "    if (!std::isfinite(xn[i])) {",
                      "      m.error_status = \"non-finite state\";",
                      "      return;",
                      "    }",
                      "  }",
                      "  for (int i = 0; i < kNumStates; ++i) x[i] = xn[i];",
                      "}", "",
                      "void step(Model& m) noexcept {", "  if (m.error_status != nullptr) return;", "  outputs(m);",
                      "  update(m);", "  if (m.error_status != nullptr) return;",
                      "  ++m.tick;", "  m.t_s = static_cast<double>(m.tick) * kBakedStep_s;", "}"]
    else:
        step_lines = ["void step_raw(double t, double* x, const double* u, const double* p, double* y) noexcept {"]
        step_lines += _rk_body(model.solver, "double", "_raw")
        step_lines += ["}", "",
                       "void step(Model& m) noexcept {", "  if (m.error_status != nullptr) return;",
                       "  double x[kNumStates];",
                       "  const double* x0 = reinterpret_cast<const double*>(&m.X);",
                       "  for (int i = 0; i < kNumStates; ++i) x[i] = x0[i];",
                       "  step_raw(m.t_s, x, reinterpret_cast<const double*>(&m.U), reinterpret_cast<const double*>(&m.P),",
                       "           reinterpret_cast<double*>(&m.Y));",
                       "  for (int i = 0; i < kNumStates; ++i) {",
                       "    if (!std::isfinite(x[i])) {",
                       "      m.error_status = \"non-finite state\";",
                       "      return;",
                       "    }",
                       "  }",
                       "  double* xm = reinterpret_cast<double*>(&m.X);",
                       "  for (int i = 0; i < kNumStates; ++i) xm[i] = x[i];",
                       "  ++m.tick;", "  m.t_s = static_cast<double>(m.tick) * kBakedStep_s;", "}"]

    cpp = [banner(model), f'#include "{model.name}/{model.name}.h"', "", "#include <algorithm>", "#include <cmath>",
           ""] + (['#include "vmsim_lanes.h"', ""] if model.lane_groups else []) + [f"namespace {ns} {{", "", "namespace {", ""]
    cpp += _sig_table("kStateInfo", model.states) + [""] + _sig_table("kInputInfo", model.inputs) + [""]
    cpp += _sig_table("kOutputInfo", model.outputs) + [""] + _sig_table("kParamInfo", model.params, True) + [""]
    cpp += ["constexpr double kDefaultInputs[] = {" + ", ".join(_num(s.default) for s in model.inputs) + "};" if ni
            else "constexpr double* kDefaultInputs = nullptr;", "",
            "}  // namespace", ""]
    cpp += ["void update_derived_raw(double* p) noexcept {", "  (void)p;"] + dbody + derived_lines + ["}", ""]
    cpp += ["void initial_states_raw(const double* p, double* x) noexcept {", "  (void)p;", "  (void)x;"] + ibody + \
        init_lines + ["}", ""]
    if discrete:
        cpp += ["void update_raw(double t, const double* x, const double* u, const double* p, double* xn) noexcept {",
                "  (void)t;", "  (void)x;", "  (void)u;", "  (void)xn;"] + body + der_lines + ["}", ""]
    else:
        cpp += ["void derivatives_raw(double t, const double* x, const double* u, const double* p, double* dx) noexcept {",
                "  (void)t;", "  (void)u;", "  (void)p;"] + body + der_lines + ["}", ""]
    if discrete:
        cpp += ["void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept {",
                "  (void)t;", "  (void)x;", "  (void)u;", "  (void)p;"] + obody + out_lines + ["}", ""]
    else:
        cpp += ["void outputs_dx_raw(double t, const double* x, const double* u, const double* p, const double* dx,",
                "                    double* y) noexcept {",
                "  (void)t;", "  (void)x;", "  (void)u;", "  (void)p;", "  (void)dx;"] + obody + out_lines + ["}", "",
                "void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept {"]
        if dots:
            cpp += ["  (void)t;", "  (void)u;", "  (void)p;"] + both_lines
        else:
            cpp += ["  outputs_dx_raw(t, x, u, p, nullptr, y);"]
        cpp += ["}", ""]
    cpp += rb_def
    cpp += ["void update_derived(Model& m) noexcept { update_derived_raw(reinterpret_cast<double*>(&m.P)); }", "",
            "void initialize(Model& m) noexcept {",
            "  update_derived(m);",
            "  initial_states_raw(reinterpret_cast<const double*>(&m.P), reinterpret_cast<double*>(&m.X));",
            "  m.t_s = 0.0;", "  m.tick = 0;", "  m.error_status = nullptr;", "  outputs(m);", "}", "",
            "void outputs(Model& m) noexcept {",
            "  outputs_raw(m.t_s, reinterpret_cast<const double*>(&m.X), reinterpret_cast<const double*>(&m.U),",
            "              reinterpret_cast<const double*>(&m.P), reinterpret_cast<double*>(&m.Y));", "}", ""]
    if not discrete:
        cpp += ["void derivatives(const Model& m, States& dX) noexcept {",
                "  derivatives_raw(m.t_s, reinterpret_cast<const double*>(&m.X), reinterpret_cast<const double*>(&m.U),",
                "                  reinterpret_cast<const double*>(&m.P), reinterpret_cast<double*>(&dX));", "}", ""]
    cpp += step_lines + ["", "void terminate(Model& m) noexcept { (void)m; }", ""]
    cpp += ["const ModelInfo& info() noexcept {", "  static constexpr ModelInfo kInfo{",
            f"      {_cstr(model.name)},", f"      {_cstr(model.description)},",
            f"      {_cstr(', '.join(model.source_files))},", f"      {_cstr(GENERATOR)},",
            "      kBakedSolver,", "      kBakedStep_s,",
            "      kNumStates,", "      kNumInputs,", "      kNumOutputs,", "      kNumParams,",
            "      kStateInfo,", "      kInputInfo,", "      kOutputInfo,", "      kParamInfo,", "      kDefaultInputs,",
            "      &initial_states_raw,", "      nullptr," if discrete else "      &derivatives_raw,",
            "      &outputs_raw,",
            "      ModelKind::kDiscrete," if discrete else "      ModelKind::kContinuous,",
            "      &update_raw," if discrete else "      nullptr,",
            "      kNumParamSlots,", "      &update_derived_raw,",
            "      nullptr," if discrete else "      &outputs_dx_raw,",
            "      nullptr," if discrete else "      &step_raw,",
            "      &derivatives_batch4," if batch_cpp is not None else "      nullptr,",
            "      &outputs_batch4," if batch_cpp is not None else "      nullptr,",
            "      &outputs_dx_batch4," if batch_cpp is not None else "      nullptr,",
            "      &step_batch4," if batch_cpp is not None else "      nullptr,",
            "      nullptr," if discrete else "      &jacobian_raw,",
            "      nullptr," if discrete else "      &kJacobianPattern,",
            "  };", "  return kInfo;", "}",
            "", f"}}  // namespace {ns}", ""]

    files = {}
    if batch_cpp is not None:
        files[f"{model.name}/{model.name}_batch4.cpp"] = "\n".join(batch_cpp)
    if not discrete:
        files[f"{model.name}/{model.name}_jacobian.cpp"] = jacobian.source(model, cxx, banner(model), ns)

    md = [f"<!-- {GENERATOR}; sources: {', '.join(model.source_files)}. GENERATED FILE: do NOT modify by hand. -->", "",
          f"# Model `{model.name}`", "", model.description, ""]
    if discrete:
        md += [f"{n} discrete states, {ni} inputs, {no} outputs, {npar} parameters. Sample time {model.sample_time_s} s.", ""]
    else:
        md += [f"{n} continuous states, {ni} inputs, {no} outputs, {npar} parameters. Baked-in solver: "
               f"{model.solver} at {model.step_s} s.", ""]
    for title, sigs in (("States", model.states), ("Inputs", model.inputs), ("Outputs", model.outputs)):
        md += [f"## {title}", "", "| # | name | unit | description |", "|---|---|---|---|"]
        md += [f"| {i} | `{s.name}` | {s.unit} | {s.description} |" for i, s in enumerate(sigs)] + [""]
    md += ["## Parameters", "", "Values tagged [A] are assumptions and [R] reconstructions: defaults to tune, not facts.",
           "A value outside its range (in the parameter's unit; a round bracket excludes that end) is refused.", "",
           "| # | name | default | range | unit | description | source |", "|---|---|---|---|---|---|---|"]
    md += [f"| {i} | `{s.name}` | {_num(s.default)} | {s.range.text()} | {s.unit} | {s.description} | {s.source} |"
           for i, s in enumerate(model.params)] + [""]
    d = model.name
    files.update({f"{d}/{d}.h": "\n".join(h), f"{d}/{d}.cpp": "\n".join(cpp), f"{d}/SIGNALS.md": "\n".join(md),
                  f"{d}/{d}_signals.h": emit_signals(model)})
    return files


def _batch_source(model, ns, der_body, out_body, both_body, has_dots):
    """<model>_batch4.cpp: the batched forms of derivatives, outputs and the baked step (plant.h)."""
    sig = "(double t, const Mem* x, const Mem* u, const Mem* p"
    cpp = [banner(model), f'#include "{model.name}/{model.name}.h"', "", "#include <algorithm>", "#include <cmath>", "",
           '#include "vmsim_lanes.h"', "", f"namespace {ns} {{", "", "namespace {", "",
           "// Every per-instance value holds the four instances (lane k: instance k); a lane group's value",
           "// holds group lane g of the four instances in .v[g]. Arrays are read and written four doubles",
           "// at a time, at the alignment of double (detail::v4du).",
           "using Real = detail::v4d;", "using Lanes = detail::v4x4;", "using Mem = detail::v4du;", "",
           f"void derivatives_b{sig}, Mem* dx) noexcept {{",
           "  (void)t;", "  (void)u;", "  (void)p;"] + _to_batch(der_body) + ["}", "",
           f"void outputs_dx_b{sig}, const Mem* dx, Mem* y) noexcept {{",
           "  (void)t;", "  (void)x;", "  (void)u;", "  (void)p;", "  (void)dx;"] + _to_batch(out_body) + ["}", ""]
    cpp += [f"void outputs_b{sig}, Mem* y) noexcept {{"]
    if has_dots:
        cpp += ["  (void)t;", "  (void)u;", "  (void)p;"] + _to_batch(both_body)
    else:
        cpp += ["  outputs_dx_b(t, x, u, p, nullptr, y);"]
    cpp += ["}", "", "void step_b(double t, Mem* x, const Mem* u, const Mem* p, Mem* y) noexcept {"]
    cpp += _rk_body(model.solver, "Mem", "_b", "Real({})") + ["}", "", "}  // namespace", ""]
    cpp += ["void derivatives_batch4(double t, const double* x4, const double* u4, const double* p4, double* dx4) noexcept {",
            "  derivatives_b(t, detail::lanes_of(x4), detail::lanes_of(u4), detail::lanes_of(p4), detail::lanes_of(dx4));",
            "}", "",
            "void outputs_batch4(double t, const double* x4, const double* u4, const double* p4, double* y4) noexcept {",
            "  outputs_b(t, detail::lanes_of(x4), detail::lanes_of(u4), detail::lanes_of(p4), detail::lanes_of(y4));",
            "}", "",
            "void outputs_dx_batch4(double t, const double* x4, const double* u4, const double* p4, const double* dx4,",
            "                       double* y4) noexcept {",
            "  outputs_dx_b(t, detail::lanes_of(x4), detail::lanes_of(u4), detail::lanes_of(p4), detail::lanes_of(dx4),",
            "               detail::lanes_of(y4));",
            "}", "",
            "void step_batch4(double t, double* x4, const double* u4, const double* p4, double* y4) noexcept {",
            "  step_b(t, detail::lanes_of(x4), detail::lanes_of(u4), detail::lanes_of(p4),",
            "         y4 != nullptr ? detail::lanes_of(y4) : nullptr);",
            "}", "", f"}}  // namespace {ns}", ""]
    return cpp


_CXX_KEYWORDS = frozenset("""alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t
char16_t char32_t class compl concept const consteval constexpr constinit const_cast continue co_await co_return
co_yield decltype default delete do double dynamic_cast else enum explicit export extern false float for friend goto
if inline int long mutable namespace new noexcept not not_eq nullptr operator or or_eq private protected public
register reinterpret_cast requires return short signed sizeof static static_assert static_cast struct switch
template this thread_local throw true try typedef typeid typename union unsigned using virtual void volatile wchar_t
while xor xor_eq""".split())

# The kinds of names in <model>_signals.h: (namespace, what, the model's list of them)
_SIGNAL_KINDS = (("state", "states", "states"), ("in", "inputs", "inputs"), ("out", "outputs", "outputs"),
                 ("param", "parameters", "params"))


def signal_families(model, names):
    """Families among `names`: for each index set (set, members) and each name in which the first
    member stands as whole words (joint_slew_rad), the names with each member in its place, when
    all exist. Returns [(family name, pattern, [names in member order])], e.g. ("joint_rad",
    "joint_{joint}_rad", [...]); the family's name is the pattern without the member."""
    have = set(names)
    out, seen = [], set()
    for set_name, members in model.index_sets:
        first = members[0].split("_")
        for n in names:
            words = n.split("_")
            for i in range(len(words) - len(first) + 1):
                if words[i:i + len(first)] != first:
                    continue
                head, tail = words[:i], words[i + len(first):]
                family = ["_".join(head + m.split("_") + tail) for m in members]
                fname = "_".join(head + tail)
                if not fname or not all(f in have for f in family) or (fname, tuple(family)) in seen:
                    continue
                seen.add((fname, tuple(family)))
                out.append((fname, "_".join(head + ["{" + set_name + "}"] + tail), family))
    return out


def emit_signals(model):
    """<model>_signals.h: a constexpr std::string_view per state, input, output and parameter name,
    and arrays of the families the model's index sets define."""
    ns = f"vmsim::gen::{model.name}::signals"
    h = [banner(model), "#pragma once", "", "#include <string_view>", "",
         f"/// The names of model `{model.name}`'s signals as compile-time constants, so that hand-written code",
         "/// naming one fails to compile when the model renames it: state::, in:: (inputs), out:: (outputs)",
         "/// and param:: hold one constant per name, equal to its text (out::chassis_roll_rad is",
         "/// \"chassis_roll_rad\"). Arrays list families of names that differ only in a member of an index set,",
         "/// in the set's order (index:: lists the sets). Standalone: it needs only <string_view>.",
         f"namespace {ns} {{", ""]
    if model.index_sets:
        h += ["/// The model's index sets: the members that families of names differ in, in order.", "namespace index {"]
        for set_name, members in model.index_sets:
            h.append(f"inline constexpr std::string_view {set_name}[] = {{{', '.join(_cstr(m) for m in members)}}};")
        h += ["}  // namespace index", ""]
    for space, what, attr in _SIGNAL_KINDS:
        sigs = getattr(model, attr)
        names = [s.name for s in sigs]
        for n in names:
            if n in _CXX_KEYWORDS:
                raise ValueError(f"{model.name}: {what[:-1]} name {n!r} is a C++ keyword")
        h += [f"/// The {what}, in declaration order.", f"namespace {space} {{"]
        h += [f"inline constexpr std::string_view {s.name}{{{_cstr(s.name)}}};  ///< [{s.unit}] "
              f"{s.description.rstrip(chr(92))}" for s in sigs]
        fams = signal_families(model, names)
        taken = set(names)
        for fname, pattern, family in fams:
            if fname in taken:
                raise ValueError(f"{model.name}: the family {pattern} of {what} would be named {fname!r}, "
                                 f"which is taken; rename the {what} or the index set")
            taken.add(fname)
            h.append(f"/// {pattern} for each {pattern[pattern.index('{') + 1:pattern.index('}')]}")
            h.append(f"inline constexpr std::string_view {fname}[] = {{{', '.join(family)}}};")
        h += [f"}}  // namespace {space}", ""]
    h += [f"}}  // namespace {ns}", ""]
    return "\n".join(h)


class _NoLets:
    """A model view without lets (initial values depend on parameters only)."""

    def __init__(self, model):
        self.lets = []


COMMON_HEADER = r'''#pragma once

#include <cmath>
#include <limits>

#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
#include <immintrin.h>
// glibc's libmvec, x86_64 vector ABI: four doubles in a ymm register (AVX2).
extern "C" __m256d _ZGVdN4v_sin(__m256d) noexcept;
extern "C" __m256d _ZGVdN4v_cos(__m256d) noexcept;
#endif

/// Interface shared by every generated model: signal tables and raw entry points.
namespace vmsim::gen {

/// Name (with its unit as a suffix), unit and description of a state, input or output.
struct SignalInfo {
  const char* name;
  const char* unit;
  const char* description;
};

/// An unbounded end of a parameter's range.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A tunable parameter: SignalInfo plus where its default value comes from ([S], [D], [A], [R] ...)
/// and the values it may take: min_value..max_value, each end excluded when its flag says so
/// (infinite ends are excluded). The default lies in the range.
struct ParamInfo {
  const char* name;
  const char* unit;
  const char* description;
  const char* source;
  double default_value;
  double min_value;    ///< [unit] lower end of the range, -kInfinity when unbounded
  double max_value;    ///< [unit] upper end of the range, kInfinity when unbounded
  bool min_exclusive;  ///< true: min_value itself is outside the range
  bool max_exclusive;  ///< true: max_value itself is outside the range

  /// True when v lies in the range (never for NaN).
  constexpr bool admits(double v) const noexcept {
    return (min_exclusive ? v > min_value : v >= min_value) && (max_exclusive ? v < max_value : v <= max_value);
  }
};

using InitialStatesFn = void (*)(const double* p, double* x) noexcept;
using DerivativesFn = void (*)(double t, const double* x, const double* u, const double* p, double* dx) noexcept;
using OutputsFn = void (*)(double t, const double* x, const double* u, const double* p, double* y) noexcept;
using UpdateFn = void (*)(double t, const double* x, const double* u, const double* p, double* x_next) noexcept;
using DerivedFn = void (*)(double* p) noexcept;
using OutputsDxFn = void (*)(double t, const double* x, const double* u, const double* p, const double* dx,
                             double* y) noexcept;
using StepFn = void (*)(double t, double* x, const double* u, const double* p, double* y) noexcept;
using JacobianFn = void (*)(double t, const double* x, const double* u, const double* p, double* jx,
                            double* ju, double* jyx, double* jyu) noexcept;

/// The structurally non-zero entries of a continuous model's Jacobians (the entries its JacobianFn
/// writes; all others are zero at every point), in compressed rows. Column c < num_states is state
/// c, column num_states + k is input k. Row r of d dx / d(x, u) has the columns
/// dx_columns[dx_begin[r]] .. dx_columns[dx_begin[r + 1] - 1], ascending; likewise row o of
/// d y / d(x, u) with y_begin and y_columns.
struct JacobianPattern {
  const int* dx_begin;  ///< num_states + 1 offsets into dx_columns
  const int* dx_columns;
  const int* y_begin;   ///< num_outputs + 1 offsets into y_columns
  const int* y_columns;
  bool time_dependent;  ///< some derivative or output reads the time t
};

/// Continuous models have derivatives (integrated by the runtime or their baked-in step);
/// discrete models have an update at their sample time (baked_step_s).
enum class ModelKind { kContinuous, kDiscrete };

/// Everything the runtime needs to wrap a generated model without knowing its C++ types.
struct ModelInfo {
  const char* name;
  const char* description;
  const char* sources;       ///< model sources in codegen_in/
  const char* generator;     ///< generator name and version
  const char* baked_solver;  ///< solver of the model's own step() ("ode4" ...)
  double baked_step_s;       ///< [s] fixed step of the model's own step()
  int num_states;
  int num_inputs;
  int num_outputs;
  int num_params;
  const SignalInfo* states;
  const SignalInfo* inputs;
  const SignalInfo* outputs;
  const ParamInfo* params;
  const double* default_inputs;
  InitialStatesFn initial_states;
  DerivativesFn derivatives;  ///< nullptr for discrete models
  OutputsFn outputs_fn;
  ModelKind kind;
  UpdateFn update;  ///< nullptr for continuous models
  /// Length of every parameter array p: num_params tunable values, then derived values that
  /// update_derived(p) computes from them. Call it after changing a parameter, before using p.
  int num_param_slots;
  DerivedFn update_derived;
  /// Continuous models: outputs from derivatives dx already evaluated at (t, x, u), e.g. the first
  /// Runge-Kutta stage of the next step (nullptr for discrete models).
  OutputsDxFn outputs_dx;
  /// Continuous models: one base step of baked_step_s with the baked-in solver, the model's own
  /// step() on arrays. Writes the outputs at (t, x) into y (unless y is nullptr) from the first
  /// stage's derivatives, then advances x in place to t + baked_step_s with u held; non-finite
  /// states stay in x for the caller to diagnose (nullptr for discrete models).
  StepFn step_raw;
  /// Continuous models: the batched forms of derivatives, outputs_fn, outputs_dx and step_raw, four
  /// instances at once with instance-minor arrays (a4[4 * i + k]: element i of instance k), each
  /// instance's results equal to the scalar forms' (nullptr for discrete models).
  DerivativesFn derivatives_batch4;
  OutputsFn outputs_batch4;
  OutputsDxFn outputs_dx_batch4;
  StepFn step_batch4;
  /// Continuous models: the Jacobians of the derivatives at (t, x, u), generated as sparse
  /// straight-line code: jx[r * num_states + c] = d dx_r / d x_c and ju[r * num_inputs + k] =
  /// d dx_r / d u_k; unless jyx is null, the outputs' too: jyx[o * num_states + c] = d y_o / d x_c
  /// and jyu[o * num_inputs + k] = d y_o / d u_k. Zero where structurally zero (nullptr for
  /// discrete models).
  JacobianFn jacobian;
  /// Continuous models: where jacobian writes, the dependencies of each derivative and output on
  /// the states and inputs (nullptr for discrete models).
  const JacobianPattern* jacobian_pattern;
};

namespace detail {

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for N values (N a multiple of 4, x 32-byte aligned).
/// With VMSIM_LIBMVEC defined on an AVX2 target, glibc's vector math library (libmvec, link with
/// -lmvec; at most 4 ulp) computes four lanes per call; otherwise std::sin and std::cos.
template <int N>
inline void sin_cos(const double* x, double* s, double* c) noexcept {
  static_assert(N % 4 == 0, "sin_cos works on groups of four");
#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
  for (int i = 0; i < N; i += 4) {
    const __m256d v = _mm256_load_pd(x + i);
    _mm256_store_pd(s + i, _ZGVdN4v_sin(v));
    _mm256_store_pd(c + i, _ZGVdN4v_cos(v));
  }
#else
  for (int i = 0; i < N; ++i) {
    s[i] = std::sin(x[i]);
    c[i] = std::cos(x[i]);
  }
#endif
}

}  // namespace detail
}  // namespace vmsim::gen
'''


LANES_HEADER = r'''#pragma once

// Four doubles as one value, for the lane groups of the generated model code (the four wheels
// ...): included by the models' .cpp files only, which are built with the models' flags.

#include <cmath>

#if defined(__AVX__)
#include <immintrin.h>
#endif
#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
// glibc's libmvec, x86_64 vector ABI: four doubles in a ymm register (AVX2).
extern "C" __m256d _ZGVdN4v_exp(__m256d) noexcept;
#endif

// Without AVX, GCC notes that a 32-byte vector is passed differently than with it. The vectors
// never cross an ABI boundary (inline helpers, locals of the model's functions), so the note is
// off for the rest of the translation unit: a generated model's .cpp, this header's only includer.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace vmsim::gen::detail {

/// Four lanes of doubles (GCC and Clang vector extension): + - * / act lane by lane, and a
/// double in an expression stands for four copies of itself.
typedef double v4d __attribute__((vector_size(32)));

/// Lane-wise square root: one vector instruction with AVX.
inline v4d v4_sqrt(v4d x) noexcept {
#if defined(__AVX__)
  return _mm256_sqrt_pd(x);
#else
  return v4d{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

/// Lane-wise e^x: glibc's libmvec with VMSIM_LIBMVEC on AVX2 (at most 4 ulp), else std::exp.
inline v4d v4_exp(v4d x) noexcept {
#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
  return _ZGVdN4v_exp(x);
#else
  return v4d{std::exp(x[0]), std::exp(x[1]), std::exp(x[2]), std::exp(x[3])};
#endif
}
'''


def _batch_lanes_header():
    """The batched forms' types and functions (vmsim_lanes.h): one detail::v4d per instance value,
    one detail::v4x4 per lane-group value; each function does, lane by lane, what its scalar
    counterpart does (std::max's a < b ? b : a, std::sqrt, the same libmvec calls)."""
    out = ['''
// --- the batched forms (<model>_batch4.cpp): four instances, one per lane ------------------------

/// Four doubles of a caller's instance-minor array (8-byte aligned): read as a v4d, written from one.
struct v4du {
  double d[4];
  operator v4d() const noexcept {
    v4d r;
    __builtin_memcpy(&r, d, sizeof r);
    return r;
  }
  v4du& operator=(v4d v) noexcept {
    __builtin_memcpy(d, &v, sizeof v);
    return *this;
  }
};
static_assert(sizeof(v4du) == 4 * sizeof(double));

/// An instance-minor array of doubles as groups of four.
inline const v4du* lanes_of(const double* a) noexcept { return reinterpret_cast<const v4du*>(a); }
inline v4du* lanes_of(double* a) noexcept { return reinterpret_cast<v4du*>(a); }

/// A double in all four lanes.
inline v4d bc(double x) noexcept { return v4d{x, x, x, x}; }
inline v4d bc(v4d x) noexcept { return x; }

/// A lane group's value for four instances: v[g] holds group lane g of instances 0..3.
struct v4x4 {
  v4d v[4];
  v4x4() = default;
  /// The group lanes a..d, each a double (the same for every instance) or a v4d.
  template <class A, class B, class C, class D>
  v4x4(A a, B b, C c, D d) noexcept : v{bc(a), bc(b), bc(c), bc(d)} {}
  /// The group lanes of results computed lane by lane.
  static v4x4 of(v4d a, v4d b, v4d c, v4d d) noexcept {
    v4x4 r;
    r.v[0] = a;
    r.v[1] = b;
    r.v[2] = c;
    r.v[3] = d;
    return r;
  }
  /// Group lane g of the four instances.
  v4d operator[](int g) const noexcept { return v[g]; }
};

inline v4x4 operator-(const v4x4& a) noexcept { return v4x4::of(-a.v[0], -a.v[1], -a.v[2], -a.v[3]); }''']
    for op in "+-*/":
        for a, b, ea, eb in (("const v4x4& a", "const v4x4& b", "a.v[{i}]", "b.v[{i}]"),
                             ("const v4x4& a", "v4d b", "a.v[{i}]", "b"), ("v4d a", "const v4x4& b", "a", "b.v[{i}]"),
                             ("const v4x4& a", "double b", "a.v[{i}]", "b"), ("double a", "const v4x4& b", "a", "b.v[{i}]")):
            terms = ", ".join(f"{ea.format(i=i)} {op} {eb.format(i=i)}" for i in range(4))
            out.append(f"inline v4x4 operator{op}({a}, {b}) noexcept {{ return v4x4::of({terms}); }}")
    out.append('''
inline v4x4 v4_sqrt(const v4x4& x) noexcept {
  return v4x4::of(v4_sqrt(x.v[0]), v4_sqrt(x.v[1]), v4_sqrt(x.v[2]), v4_sqrt(x.v[3]));
}
inline v4x4 v4_exp(const v4x4& x) noexcept {
  return v4x4::of(v4_exp(x.v[0]), v4_exp(x.v[1]), v4_exp(x.v[2]), v4_exp(x.v[3]));
}

/// std::max and std::min lane by lane (a < b ? b : a and b < a ? b : a), a double in every lane.
inline v4d max(v4d a, v4d b) noexcept { return a < b ? b : a; }
inline v4d max(double a, v4d b) noexcept { return max(bc(a), b); }
inline v4d max(v4d a, double b) noexcept { return max(a, bc(b)); }
inline v4d min(v4d a, v4d b) noexcept { return b < a ? b : a; }
inline v4d min(double a, v4d b) noexcept { return min(bc(a), b); }
inline v4d min(v4d a, double b) noexcept { return min(a, bc(b)); }
/// Correctly rounded, as std::sqrt.
inline v4d sqrt(v4d x) noexcept { return v4_sqrt(x); }''')
    for fn in ("asinh", "atan", "sin", "cos", "exp"):
        out.append(f"/// std::{fn} on each lane (the scalar forms call std::{fn}).")
        out.append(f"inline v4d {fn}(v4d x) noexcept {{ return v4d{{std::{fn}(x[0]), std::{fn}(x[1]), std::{fn}(x[2]), std::{fn}(x[3])}}; }}")
    out.append('''
/// s[i] = sin(x[i]), c[i] = cos(x[i]) for N values of four instances each: what sin_cos<N> on
/// doubles (vmsim_model.h) computes for each instance, libmvec's four lanes or std::sin and std::cos.
template <int N>
inline void sin_cos(const v4d* x, v4d* s, v4d* c) noexcept {
  for (int i = 0; i < N; ++i) {
#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
    s[i] = _ZGVdN4v_sin(x[i]);
    c[i] = _ZGVdN4v_cos(x[i]);
#else
    s[i] = v4d{std::sin(x[i][0]), std::sin(x[i][1]), std::sin(x[i][2]), std::sin(x[i][3])};
    c[i] = v4d{std::cos(x[i][0]), std::cos(x[i][1]), std::cos(x[i][2]), std::cos(x[i][3])};
#endif
  }
}
''')
    return "\n".join(out)


def _range_summary(m):
    """One MODELS.md row: how many of a model's parameters have which kind of range."""
    inf = float("inf")
    rs = [p.range for p in m.params]
    both = sum(1 for r in rs if r.lo > -inf and r.hi < inf)
    pos = sum(1 for r in rs if r.lo == 0 and r.lo_open and r.hi == inf)
    nonneg = sum(1 for r in rs if r.lo == 0 and not r.lo_open and r.hi == inf)
    free = sum(1 for r in rs if r.lo == -inf and r.hi == inf)
    return f"| `{m.name}` | {len(rs)} | {both} | {pos} | {nonneg} | {free} |"


def emit_common(models):
    files = {"vmsim_model.h": banner(None) + COMMON_HEADER, "vmsim_lanes.h": banner(None) + LANES_HEADER + _batch_lanes_header() +
             "\n}  // namespace vmsim::gen::detail\n"}
    cm = [banner(None, "#").rstrip(), "",
          "# The generated models, one static library each plus an aggregate target; position independent,",
          "# for the shared objects that link them (the Python module, the FMUs).",
          "add_library(vmsim_generated INTERFACE)",
          "target_include_directories(vmsim_generated INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})"]
    for m in models:
        srcs = f"{m.name}/{m.name}.cpp" + (f" {m.name}/{m.name}_batch4.cpp" if getattr(m, "batch_forms", False) else "")
        if m.kind == "continuous":
            srcs += f" {m.name}/{m.name}_jacobian.cpp"
        cm += [f"add_library(vmsim_model_{m.name} STATIC {srcs})",
               f"target_include_directories(vmsim_model_{m.name} PUBLIC ${{CMAKE_CURRENT_SOURCE_DIR}})",
               f"set_target_properties(vmsim_model_{m.name} PROPERTIES POSITION_INDEPENDENT_CODE ON)",
               f"target_link_libraries(vmsim_model_{m.name} PRIVATE vmsim_generated_flags)",
               f"target_link_libraries(vmsim_generated INTERFACE vmsim_model_{m.name})"]
        if m.kind == "continuous":
            # one basic block of thousands of independent products: GCC's scheduling before
            # register allocation (vmsim_generated_flags) costs minutes on it and gains nothing
            cm += [f"set_source_files_properties({m.name}/{m.name}_jacobian.cpp PROPERTIES COMPILE_OPTIONS",
                   '                            "$<$<CXX_COMPILER_ID:GNU>:-fno-schedule-insns;-fno-sched-pressure>")']
    files["CMakeLists.txt"] = "\n".join(cm) + "\n"
    reg = [banner(None), "#pragma once", ""] + [f'#include "{m.name}/{m.name}.h"' for m in models] + [
        "", "namespace vmsim::gen {", "", "/// Number of generated models linked into vmsim_generated.",
        f"inline constexpr int kNumModels = {len(models)};", "",
        "/// Signal tables and entry points of generated model i (0 <= i < kNumModels).",
        "inline const ModelInfo& model_info(int i) noexcept {", "  switch (i) {"]
    reg += [f"    case {i}: return {m.name}::info();" for i, m in enumerate(models[:-1])]
    reg += [f"    default: return {models[-1].name}::info();", "  }", "}", "", "}  // namespace vmsim::gen", ""]
    files["all_models.h"] = "\n".join(reg)
    files["MODELS.md"] = "\n".join([f"<!-- {GENERATOR}. GENERATED FILE: do NOT modify by hand. -->", "",
                                    "# Generated models", ""] +
                                   [f"- [`{m.name}`]({m.name}/SIGNALS.md): {m.description}" for m in models] +
                                   ["", "Hand-written code names their signals through compile-time constants in "
                                    "`<model>/<model>_signals.h`", "(`vmsim::gen::plant::signals::out::chassis_roll_rad`; "
                                    "codegen_in/README.md, \"Signal-name constants\")."] +
                                   ["", "## Parameter ranges", "",
                                    "Every parameter declares the values it may take, in the `range` column of its model's "
                                    "parameter table:",
                                    "`[a, b]` includes both ends, a round bracket excludes its end, `(0, inf)` is any "
                                    "positive value, `[0, inf)` any value",
                                    "from zero up. The runtime refuses a value outside the range (a scenario's `params:`, "
                                    "`vmsim maneuver --param`)",
                                    "with an error naming the parameter, the value and the range.", "", "| model | "
                                    "parameters | bounded above and below | positive (`(0, inf)`) | "
                                    "non-negative (`[0, inf)`) | unbounded |", "|---|---|---|---|---|---|"] +
                                   [_range_summary(m) for m in models]) + "\n"
    return files
