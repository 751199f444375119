"""The Jacobians of a continuous model's derivatives, d(dx)/dx and d(dx)/du, and of its outputs,
d(y)/dx and d(y)/du, as straight-line sparse code: forward-mode differentiation of the model's
equations, one partial derivative per use.

Every let carries the gradient of its value with respect to the states and inputs it depends on
(its support: most lets depend on a few of them), so the code computes only the structurally
non-zero entries. The mechanics' accelerations acc = M^-1 rhs are differentiated as
d(acc) = M^-1 (d(rhs) - d(M) acc): the mass matrix is factorised once (LDL^T, loops) and solved for
each state or input that the mass matrix or the right-hand side depends on. An output that uses a
state derivative (dot(state)) takes that derivative's row of d(dx)/dx and d(dx)/du.
"""

import re

import sympy as sp


def _load_symbols(model):
    """Symbols that print as the array elements of states, inputs and parameters."""
    loads = {}
    for arr, sigs in (("x", model.states), ("u", model.inputs), ("p", model.params)):
        for i, s in enumerate(sigs):
            loads[s.symbol] = sp.Symbol(f"{arr}[{i}]", real=True)
    return loads


def _line(code):
    """C++ of an expression on one line (a conditional prints over several)."""
    return " ".join(code.split())


class _Forward:
    """Straight-line primal and tangent code of a sequence of named expressions."""

    def __init__(self, model, cxx):
        self.cxx = cxx
        self.loads = _load_symbols(model)
        n, ni = len(model.states), len(model.inputs)
        # the independent variables: states 0..n-1, then inputs n..n+ni-1
        self.supp = {}
        for i, s in enumerate(model.states):
            self.supp[s.symbol] = {i}
        for k, s in enumerate(model.inputs):
            self.supp[s.symbol] = {n + k}
        self.seed = set(self.supp)  # their gradient is a unit vector, not a variable
        self.alias = {}  # symbol -> function of the column giving its gradient's C++ (a Jacobian entry)
        self.lines = []
        self.count = 0
        self.nvars = n + ni

    def grad(self, s, j):
        if s in self.seed:
            return None  # 1
        if s in self.alias:
            return self.alias[s](j)
        return f"d_{s.name}_{j}"

    def define(self, name, expr):
        """`const double name = expr;` and its gradient `d_name_J` for J in its support."""
        expr = sp.sympify(expr)
        sym = sp.Symbol(name, real=True)
        deps = sorted((s for s in expr.free_symbols if self.supp.get(s)), key=lambda s: s.name)
        support = set()
        for s in deps:
            support |= self.supp[s]
        self.supp[sym] = support
        if not support:
            self.lines.append(f"  const double {name} = {_line(self.cxx(expr.xreplace(self.loads)))};")
            return sym
        # min and max as branches: their derivative is then one branch's, not a product of steps
        smooth = expr.rewrite(sp.Piecewise) if expr.has(sp.Min, sp.Max) else expr
        partials = [sp.diff(smooth, s) for s in deps]
        # the value and its partial derivatives share their subexpressions (a square root and its
        # reciprocal, an exponential)
        reps, reduced = sp.cse([expr.xreplace(self.loads)] + [q.xreplace(self.loads) for q in partials],
                               symbols=sp.numbered_symbols(f"jq{self.count}_"), optimizations=None)
        self.count += 1
        for v, e in reps:
            self.lines.append(f"  const double {v} = {_line(self.cxx(e))};")
        self.lines.append(f"  const double {name} = {_line(self.cxx(reduced[0]))};")
        pnames = []
        for q in reduced[1:]:
            if q.is_Number or q.is_Symbol:
                pnames.append(self.cxx(q))
            else:
                pn = f"jp{self.count}_{len(pnames)}"
                self.lines.append(f"  const double {pn} = {_line(self.cxx(q))};")
                pnames.append(pn)
        for j in sorted(support):
            terms = []
            for s, pn in zip(deps, pnames):
                if j not in self.supp[s] or pn in ("0", "0.0"):
                    continue
                g = self.grad(s, j)
                terms.append(pn if g is None else f"{pn} * {g}")
            self.lines.append(f"  const double d_{name}_{j} = {' + '.join(terms) if terms else '0.0'};")
        return sym


def _entry(x_name, u_name, row, j, n, ni):
    """The element of d(row)/d(variable j) in jacobian_raw's arrays: variables 0..n-1 are the states
    (x_name[row * n + j]), the rest the inputs (u_name[row * ni + j - n])."""
    return f"{x_name}[{row * n + j}]" if j < n else f"{u_name}[{row * ni + j - n}]"


def jacobian_body(model, cxx):
    """The body of jacobian_raw(t, x, u, p, jx, ju, jyx, jyu): jx[r * n + c] = d(dx_r)/dx_c,
    ju[r * ni + k] = d(dx_r)/du_k and, unless jyx is null, jyx[o * n + c] = d(y_o)/dx_c and
    jyu[o * ni + k] = d(y_o)/du_k; zero where structurally zero."""
    n, ni = len(model.states), len(model.inputs)
    f = _Forward(model, cxx)
    out = [f"  for (int i = 0; i < {n * n}; ++i) jx[i] = 0.0;"]
    if ni:
        out.append(f"  for (int i = 0; i < {n * ni}; ++i) ju[i] = 0.0;")
    # the lets the derivatives depend on, in their order (outputs' lets are not needed)
    targets = list(model.ders.values())
    if model.mech:
        targets += list(model.mech[0]) + list(model.mech[1])
    defs = {sym: expr for sym, expr, _, _ in model.lets}
    needed, todo = set(), [s for e in targets for s in sp.sympify(e).free_symbols]
    while todo:
        s = todo.pop()
        if s in defs and s not in needed:
            needed.add(s)
            todo += list(defs[s].free_symbols)
    for sym, expr, _, _ in model.lets:
        if sym in needed:
            f.define(sym.name, expr)
    idx = {s.symbol: i for i, s in enumerate(model.states)}
    writes = []

    def put(row, name_sym):
        for j in sorted(f.supp[name_sym]):
            g = f"d_{name_sym.name}_{j}"
            writes.append(f"  {_entry('jx', 'ju', row, j, n, ni)} = {g};")

    if model.mech:
        M, rhs, mstates = model.mech
        k = len(mstates)
        msym = {}
        for i in range(k):
            for j in range(i + 1):
                if M[i, j] != 0:
                    msym[(i, j)] = f.define(f"jm{i}_{j}", M[i, j])
        rsym = [f.define(f"jr{i}", rhs[i]) for i in range(k)]
        lines = f.lines
        lines.append(f"  // the mass matrix, factorised once: M = L D L^T ({k} x {k}, lower triangle)")
        lines.append(f"  double m[{k}][{k}] = {{}};")
        for (i, j), s in msym.items():
            lines.append(f"  m[{i}][{j}] = {s.name};")
        lines.append(f"  double acc[{k}] = {{{', '.join(s.name for s in rsym)}}};")
        lines.append(f"  ldlt_factor<{k}>(m);")
        lines.append(f"  ldlt_solve<{k}>(m, acc);")
        cols = set()
        for s in list(msym.values()) + rsym:
            cols |= f.supp[s]
        f.mech_cols = cols
        cols = sorted(cols)
        nc = len(cols)
        lines.append(f"  // d(acc)/d(var j) = M^-1 (d(rhs) - d(M) acc) for the {nc} states and inputs that M and rhs")
        lines.append("  // depend on, one column each, solved together")
        # columns padded to whole vectors of four: GCC's -O2 vectorises only loops without a remainder
        width = (nc + 3) // 4 * 4
        lines.append(f"  double dacc[{k}][{width}] = {{}};")
        for q, j in enumerate(cols):
            for i in range(k):
                terms = []
                if j in f.supp[rsym[i]]:
                    terms.append(f"d_{rsym[i].name}_{j}")
                for l in range(k):
                    key = (max(i, l), min(i, l))
                    if key in msym and j in f.supp[msym[key]]:
                        terms.append(f"- d_{msym[key].name}_{j} * acc[{l}]")
                if terms:
                    lines.append(f"  dacc[{i}][{q}] = {' '.join(terms).lstrip('+ ')};")
        lines.append(f"  ldlt_solve_columns<{k}, {width}>(m, dacc);")
        for q, j in enumerate(cols):
            for i, s in enumerate(mstates):
                row = idx[s]
                lines.append(f"  {_entry('jx', 'ju', row, j, n, ni)} = dacc[{i}][{q}];")
    for s, e in model.ders.items():
        put(idx[s], f.define(f"jd_{s.name}", e))
    body = out + f.lines + writes
    return body + _output_lines(model, f, defs, needed, idx)


def _output_lines(model, f, defs, needed, idx):
    """The outputs' Jacobians, after the derivatives' (an output may use a state derivative), in a
    block that runs only when they are asked for."""
    n, ni, no = len(model.states), len(model.inputs), len(model.outputs)
    f.lines = []
    f.lines.append("  if (jyx != nullptr) {")
    f.lines.append(f"    for (int i = 0; i < {no * n}; ++i) jyx[i] = 0.0;")
    if ni:
        f.lines.append(f"    for (int i = 0; i < {no * ni}; ++i) jyu[i] = 0.0;")

    # a state derivative: its value and its row of the derivatives' Jacobians
    mrow = {s: i for i, s in enumerate(model.mech[2])} if model.mech else {}
    for s, dot in model._dot.items():
        row = idx[s]
        if s in mrow:
            f.loads[dot] = sp.Symbol(f"acc[{mrow[s]}]", real=True)
            f.supp[dot] = set(f.mech_cols)
        else:
            jd = sp.Symbol(f"jd_{s.name}", real=True)
            f.loads[dot] = jd
            f.supp[dot] = set(f.supp.get(jd, set()))
        f.alias[dot] = (lambda r: lambda j: _entry("jx", "ju", r, j, n, ni))(row)
    todo = [v for o in model.outputs for v in o.expr.free_symbols]
    more = set()
    while todo:
        v = todo.pop()
        if v in defs and v not in needed and v not in more:
            more.add(v)
            todo += list(defs[v].free_symbols)
    for sym, expr, _, _ in model.lets:
        if sym in more:
            f.define(sym.name, expr)
    writes = []
    for r, o in enumerate(model.outputs):
        y = f.define(f"jy_{o.name}", o.expr)
        for j in sorted(f.supp[y]):
            writes.append(f"    {_entry('jyx', 'jyu', r, j, n, ni)} = d_{y.name}_{j};")
    return [("  " + line) if line.startswith("  const double") else line for line in f.lines] + writes + ["  }"]


def _prune(lines):
    """Drops the definitions `const double NAME = ...;` that nothing reads (a product whose partial
    derivative vanished), until none is left."""
    ident = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
    define = re.compile(r"^\s*const double ([A-Za-z_][A-Za-z0-9_]*) = (.*);$")
    while True:
        uses = {}
        for line in lines:
            m = define.match(line)
            text = m.group(2) if m else line
            for name in ident.findall(text):
                uses[name] = uses.get(name, 0) + 1
        kept = [line for line in lines if not ((m := define.match(line)) and uses.get(m.group(1), 0) == 0)]
        if len(kept) == len(lines):
            return kept
        lines = kept


_WRITE = re.compile(r"^\s*(jx|ju|jyx|jyu)\[(\d+)\] = ")


def pattern(model, body):
    """The entries the body writes, as (the rows of d dx/d(x, u), the rows of d y/d(x, u)): each row
    a sorted list of columns, states 0..n-1 then inputs n..n+ni-1; and whether any derivative or
    output reads the time (conservatively: any let does)."""
    n, ni = len(model.states), len(model.inputs)
    dx = [set() for _ in model.states]
    y = [set() for _ in model.outputs]
    for line in body:
        m = _WRITE.match(line)
        if not m:
            continue
        arr, i = m.group(1), int(m.group(2))
        rows, width, first = {"jx": (dx, n, 0), "ju": (dx, ni, n), "jyx": (y, n, 0), "jyu": (y, ni, n)}[arr]
        rows[i // width].add(first + i % width)
    t = sp.Symbol("t", real=True)
    exprs = list(model.ders.values()) + [o.expr for o in model.outputs] + [e for _, e, _, _ in model.lets]
    if model.mech:
        exprs += list(model.mech[0]) + list(model.mech[1])
    time_dependent = any(t in sp.sympify(e).free_symbols for e in exprs)
    return [sorted(r) for r in dx], [sorted(r) for r in y], time_dependent


def _compressed(name, rows):
    """C++ arrays NAME_begin and NAME_columns of compressed rows."""
    begin, cols = [0], []
    for r in rows:
        cols += r
        begin.append(len(cols))

    def wrap(decl, values):
        out, line = [], f"{decl} = {{"
        for v in values:
            item = f"{v}, "
            if len(line) + len(item) > 110:
                out.append(line.rstrip())
                line = "    "
            line += item
        out.append(line.rstrip().rstrip(",") + "};")
        return out

    return wrap(f"constexpr int k{name}Begin[{len(begin)}]", begin) + \
        wrap(f"constexpr int k{name}Columns[{max(len(cols), 1)}]", cols or [0])


def source(model, cxx, banner, ns):
    """<model>_jacobian.cpp: jacobian_raw() of the model's header, and the pattern of its entries."""
    n, ni = len(model.states), len(model.inputs)
    body = _prune(jacobian_body(model, cxx))
    dx_rows, y_rows, time_dependent = pattern(model, body)
    tail = ["", "namespace {", "",
            "// The entries jacobian_raw() writes, row by row: columns 0 .. kNumStates - 1 are the states,",
            "// then the inputs.", ""] + _compressed("Dx", dx_rows) + _compressed("Y", y_rows) + \
        ["", "}  // namespace", "",
         "const JacobianPattern kJacobianPattern{kDxBegin, kDxColumns, kYBegin, kYColumns, "
         f"{'true' if time_dependent else 'false'}}};"]
    head = [banner, f'#include "{model.name}/{model.name}.h"', "", "#include <cmath>", "", f"namespace {ns} {{", "",
            "namespace {", "", LDLT_HELPERS.rstrip(), "", "}  // namespace", "",
            "void jacobian_raw(double t, const double* x, const double* u, const double* p, double* jx,",
            "                  double* ju, double* jyx, double* jyu) noexcept {", "  (void)t;", "  (void)x;",
            "  (void)u;", "  (void)p;"]
    if ni == 0:
        head += ["  (void)ju;", "  (void)jyu;"]
    return "\n".join(head + body + ["}"] + tail + ["", f"}}  // namespace {ns}", ""])


LDLT_HELPERS = """// Dense LDL^T of the lower triangle of a K x K symmetric positive definite matrix, in place
// (L below the diagonal, D on it), and the solve of L D L^T v = b in place of b.
template <int K>
inline void ldlt_factor(double (&m)[K][K]) noexcept {
  for (int j = 0; j < K; ++j) {
    double d = m[j][j];
    for (int c = 0; c < j; ++c) d -= m[j][c] * m[j][c] * m[c][c];
    m[j][j] = d;
    for (int i = j + 1; i < K; ++i) {
      double s = m[i][j];
      for (int c = 0; c < j; ++c) s -= m[i][c] * m[j][c] * m[c][c];
      m[i][j] = s / d;
    }
  }
}
template <int K>
inline void ldlt_solve(const double (&m)[K][K], double (&b)[K]) noexcept {
  for (int i = 0; i < K; ++i)
    for (int c = 0; c < i; ++c) b[i] -= m[i][c] * b[c];
  for (int i = 0; i < K; ++i) b[i] /= m[i][i];
  for (int i = K - 1; i >= 0; --i)
    for (int c = i + 1; c < K; ++c) b[i] -= m[c][i] * b[c];
}
// y -= a x over a row of N (distinct rows: vectorised whole when N is a multiple of four).
template <int N>
inline void row_minus(double* __restrict y, const double* __restrict x, double a) noexcept {
  for (int q = 0; q < N; ++q) y[q] -= a * x[q];
}
// The same solve for N right-hand sides at once, the columns of b: each column gets the operations
// of ldlt_solve in the same order (the same result), and the innermost loop runs along a row.
template <int K, int N>
inline void ldlt_solve_columns(const double (&m)[K][K], double (&b)[K][N]) noexcept {
  for (int i = 0; i < K; ++i)
    for (int c = 0; c < i; ++c) row_minus<N>(b[i], b[c], m[i][c]);
  for (int i = 0; i < K; ++i)
    for (int q = 0; q < N; ++q) b[i][q] /= m[i][i];
  for (int i = K - 1; i >= 0; --i)
    for (int c = i + 1; c < K; ++c) row_minus<N>(b[i], b[c], m[c][i]);
}
"""
