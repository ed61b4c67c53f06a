"""Failures are typed inside: every failure code is a member of FailureCode, and a failure document is built by hand
(a `{"code": ...}` literal) only where bt_pour meets JSON (the MCP server, the command line's output)."""

from __future__ import annotations

import ast

from bt_pour.failures import Failure, FailureCode
from tests.helpers import ROOT

PKG = ROOT / "bt_pour"
# Where a failure document may be written as a dict literal: the JSON boundary.
BOUNDARY = {
    "protocol/server.py",  # JSON-RPC / HTTP error bodies
    "protocol/stdio.py",
    "protocol/contracts.py",  # the failure's JSON schema
    "cli",  # the command line's JSON output
}
# Not failures: the trial record's code stamp (`{"code": <commit>, ...}`).
NOT_FAILURES = {"eval/harness.py"}
# The resolver helper's area (issue 26), not moved in this change: its documents are still built by hand.
NOT_YET = {"semantic"}
CODE_CALLS = {"failed_doc", "_fail", "_failure", "_print_failure"}  # helpers that take a code as a string


def _where(rel: str, names: set[str]) -> bool:
    return rel in names or rel.split("/")[0] in names


def _files():
    for path in sorted(PKG.rglob("*.py")):
        yield path.relative_to(PKG).as_posix(), ast.parse(path.read_text())


def _literal_codes(tree: ast.AST):
    """(line, code) of every string constant used as a failure code in a module."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Dict):
            for k, v in zip(node.keys, node.values, strict=True):
                if isinstance(k, ast.Constant) and k.value == "code" and isinstance(v, ast.Constant):
                    yield node.lineno, v.value
        elif isinstance(node, ast.keyword) and node.arg == "code" and isinstance(node.value, ast.Constant):
            yield node.value.lineno, node.value.value
        elif isinstance(node, ast.Call):
            name = getattr(node.func, "id", None) or getattr(node.func, "attr", None)
            if name in CODE_CALLS:
                for a in node.args:  # a code is a CamelCase word; messages and stages are not
                    if isinstance(a, ast.Constant) and isinstance(a.value, str) and a.value.isidentifier():
                        if a.value[:1].isupper():
                            yield a.lineno, a.value


def test_every_failure_code_in_the_package_is_a_member_of_the_enum():
    known = {c.value for c in FailureCode}
    bad = [
        f"{rel}:{line}: {code!r}" for rel, tree in _files() for line, code in _literal_codes(tree) if code not in known
    ]
    assert not bad, bad


def test_a_failure_document_is_built_by_hand_only_at_the_json_boundary():
    bad = []
    for rel, tree in _files():
        if _where(rel, BOUNDARY | NOT_FAILURES | NOT_YET):
            continue
        for node in ast.walk(tree):
            if isinstance(node, ast.Dict) and any(isinstance(k, ast.Constant) and k.value == "code" for k in node.keys):
                bad.append(f"{rel}:{node.lineno}")
    assert not bad, f"build a Failure (failures.Failure) instead: {bad}"


def test_a_failure_document_keeps_only_the_fields_it_was_made_with():
    """The shape hand-built documents had (trial records and the CLI's JSON depend on it): no empty field or
    evidence, keys in the model's order."""
    doc = Failure(code=FailureCode.Cancelled, stage="fsm", message="m").document()
    assert doc == {"code": "Cancelled", "stage": "fsm", "message": "m"} and list(doc) == ["code", "stage", "message"]
    full = Failure(code=FailureCode.Cancelled, stage="fsm", message="m").model_dump(mode="json")
    assert full == {"code": "Cancelled", "stage": "fsm", "field": None, "message": "m", "evidence": {}}
