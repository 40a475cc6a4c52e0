"""SymPy -> CasADi code generation: plain-Python modules that build named casadi.Functions.

The emitted module imports casadi alone. Each function is built from SX symbols, with the
common subexpressions of all its outputs shared (``sympy.cse``, canonical order, fixed
names ``w0, w1, ...``), so the output is a deterministic function of the expressions.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.printing.str import StrPrinter


@dataclass(frozen=True)
class Argument:
    """A named input vector of a generated function."""

    name: str
    symbols: tuple[sp.Symbol, ...]
    doc: str


@dataclass(frozen=True)
class Output:
    """A named output (column vector or matrix) of a generated function."""

    name: str
    value: sp.Matrix
    doc: str


@dataclass(frozen=True)
class FunctionSpec:
    name: str
    doc: str
    inputs: tuple[Argument, ...]
    outputs: tuple[Output, ...]


class CasadiPrinter(StrPrinter):
    """Prints SymPy expressions as Python source over casadi SX (module imported as ``ca``)."""

    _FUNCTIONS = {
        "sin": "ca.sin",
        "cos": "ca.cos",
        "tan": "ca.tan",
        "tanh": "ca.tanh",
        "sinh": "ca.sinh",
        "cosh": "ca.cosh",
        "exp": "ca.exp",
        "log": "ca.log",
        "Abs": "ca.fabs",
        "sign": "ca.sign",
        "atan2": "ca.atan2",
    }

    def _print_Function(self, expr):
        name = type(expr).__name__
        if name not in self._FUNCTIONS:
            raise NotImplementedError(f"no CasADi mapping for SymPy function {name}")
        return f"{self._FUNCTIONS[name]}({', '.join(self._print(a) for a in expr.args)})"

    def _print_Pow(self, expr, rational=False):
        base, e = expr.args
        if e == sp.S.Half:
            return f"ca.sqrt({self._print(base)})"
        if e == -sp.S.Half:
            return f"(1/ca.sqrt({self._print(base)}))"
        if e.is_Integer and e < 0:
            return f"(1/({self._print(base)})**{-int(e)})"
        if e.is_Integer:
            return f"({self._print(base)})**{int(e)}"
        return f"({self._print(base)})**({self._print(e)})"

    def _print_Rational(self, expr):
        return f"({expr.p}/{expr.q})"

    def _print_Integer(self, expr):
        return str(int(expr))

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_Pi(self, expr):
        return repr(float(sp.pi))

    def _print_Max(self, expr):
        args = [self._print(a) for a in expr.args]
        out = args[0]
        for a in args[1:]:
            out = f"ca.fmax({out}, {a})"
        return out

    def _print_Min(self, expr):
        args = [self._print(a) for a in expr.args]
        out = args[0]
        for a in args[1:]:
            out = f"ca.fmin({out}, {a})"
        return out

    def _print_And(self, expr):
        args = [self._print(a) for a in expr.args]
        out = args[0]
        for a in args[1:]:
            out = f"ca.logic_and({out}, {a})"
        return out

    def _print_Relational(self, expr):
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_BooleanTrue(self, expr):
        return "1"

    def _print_Piecewise(self, expr):
        *pieces, (last, cond) = expr.args
        if cond != sp.true:
            raise NotImplementedError("Piecewise needs a final (expr, True) piece")
        out = self._print(last)
        for e, c in reversed(pieces):
            out = f"ca.if_else({self._print(c)}, {self._print(e)}, {out})"
        return out


def _format_docstring(text: str, indent: str) -> str:
    lines = text.strip("\n").splitlines()
    body = "\n".join((indent + ln) if ln.strip() else "" for ln in lines)
    return f'{indent}"""\n{body}\n{indent}"""\n'


def render_function(spec: FunctionSpec, printer: CasadiPrinter | None = None) -> str:
    """Python source of ``def <name>() -> casadi.Function``."""
    printer = printer or CasadiPrinter()
    flat = []
    for out in spec.outputs:
        m = sp.Matrix(out.value)
        flat.extend(m[i, j] for j in range(m.cols) for i in range(m.rows))
    replacements, reduced = sp.cse(
        flat, symbols=sp.numbered_symbols("w"), order="canonical", optimizations=None
    )

    lines = [f"def {spec.name}():\n", _format_docstring(spec.doc, "    ")]
    for arg in spec.inputs:
        lines.append(f'    {arg.name} = ca.SX.sym("{arg.name}", {len(arg.symbols)})\n')
        names = ", ".join(s.name for s in arg.symbols)
        if len(arg.symbols) == 1:
            lines.append(f"    {names} = {arg.name}[0]\n")
        else:
            lines.append(f"    {names} = ca.vertsplit({arg.name})\n")
    for sym, expr in replacements:
        lines.append(f"    {sym.name} = {printer.doprint(expr)}\n")
    k = 0
    out_names = []
    for out in spec.outputs:
        m = sp.Matrix(out.value)
        rows, cols, vals = [], [], []
        for j in range(m.cols):
            for i in range(m.rows):
                e = reduced[k]
                k += 1
                if e != 0:
                    rows.append(i)
                    cols.append(j)
                    vals.append(printer.doprint(e))
        name = f"out_{out.name}"
        out_names.append(name)
        if not vals:
            lines.append(f"    {name} = ca.SX({m.rows}, {m.cols})\n")
            continue
        lines.append(
            f"    {name} = ca.SX(ca.Sparsity.triplet({m.rows}, {m.cols}, {rows}, {cols}), ca.vertcat(\n"
        )
        for v in vals:
            lines.append(f"        {v},\n")
        lines.append("    ))\n")
    ins = ", ".join(a.name for a in spec.inputs)
    in_names = ", ".join(f'"{a.name}"' for a in spec.inputs)
    outs_q = ", ".join(f'"{o.name}"' for o in spec.outputs)
    lines.append(
        f'    return ca.Function("{spec.name}", [{ins}], [{", ".join(out_names)}], '
        f"[{in_names}], [{outs_q}])\n"
    )
    return "".join(lines)


def render_module(
    *, header: list[str], doc: str, constants: dict[str, object], functions: list[FunctionSpec]
) -> str:
    """A whole generated module: header comment, docstring, constants, builder functions."""
    parts = ["".join(f"# {h}\n" if h else "#\n" for h in header)]
    parts.append(_format_docstring(doc, ""))
    parts.append("\nimport casadi as ca\n\n")
    for key, value in constants.items():
        parts.append(f"{key} = {value!r}\n")
    parts.append(f"FUNCTIONS = {tuple(f.name for f in functions)!r}\n")
    for spec in functions:
        parts.append("\n\n")
        parts.append(render_function(spec))
    return "".join(parts)
