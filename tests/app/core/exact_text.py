"""Read an exact entry back to its value, as a check independent of how it was written."""

import ast
import math
import operator
import re

_OPERATORS = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
}


def value_of(text: str) -> float:
    """The value of an entry such as ``(2 + √2 − √6)/6``, ``−2√6/3`` or ``(1+√3)\\n/3``."""
    expression = text.replace("−", "-").replace("\n", "")
    expression = re.sub(r"(\d)√(\d+)", r"\1*sqrt(\2)", expression)
    expression = re.sub(r"√(\d+)", r"sqrt(\1)", expression)
    return _evaluate(ast.parse(expression, mode="eval").body)


def _evaluate(node: ast.expr) -> float:
    if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
        return float(node.value)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return -_evaluate(node.operand)
    if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
        return _OPERATORS[type(node.op)](_evaluate(node.left), _evaluate(node.right))
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "sqrt":
        (argument,) = node.args
        return math.sqrt(_evaluate(argument))
    raise ValueError(f"expected an exact entry, got {ast.unparse(node)!r}")
