"""Contracts generated from a manifest: JSON Schema (draft 2020-12) in and out, and a pydantic model."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field, create_model

from bt_pour.failures import FailureCode
from bt_pour.protocol.manifest import ParameterSpec, SkillManifest
from bt_pour.scene.description import OBJECT_ID_PATTERN

DRAFT = "https://json-schema.org/draft/2020-12/schema"
_JSON_TYPES = {
    "object_id": "string",
    "number": "number",
    "integer": "integer",
    "boolean": "boolean",
    "string": "string",
    "array": "array",
}
_PY_TYPES: dict[str, Any] = {"object_id": str, "number": float, "integer": int, "boolean": bool, "string": str}


def parameter_schema(p: ParameterSpec, bounds: bool = True) -> dict[str, Any]:
    """JSON Schema of one parameter; `bounds=False` leaves the numeric bounds to the range stage."""
    s: dict[str, Any] = {"type": _JSON_TYPES[p.type]}
    if p.description:
        s["description"] = p.description + (f" ({p.unit})" if p.unit else "")
    if p.type == "array":
        s["items"] = _scalar_schema(p.items, p.string_bound)  # type: ignore[arg-type]
        s["maxItems"] = p.max_items
    else:
        s |= _scalar_schema(p.type, p.string_bound)
    if p.enum is not None:
        s["enum"] = p.enum
    if bounds:
        for key, js in (
            ("minimum", "minimum"),
            ("maximum", "maximum"),
            ("exclusive_minimum", "exclusiveMinimum"),
            ("exclusive_maximum", "exclusiveMaximum"),
        ):
            v = getattr(p, key)
            if v is not None:
                s[js] = v
    if p.default is not None:
        s["default"] = p.default
    return s


def _scalar_schema(kind: str, max_length: int | None) -> dict[str, Any]:
    """Type and length bounds of one scalar (a parameter, or an array's item)."""
    s: dict[str, Any] = {"type": _JSON_TYPES[kind]}
    if kind == "object_id":
        s["minLength"] = 1
        s["pattern"] = OBJECT_ID_PATTERN
    if max_length is not None:
        s["maxLength"] = max_length
    return s


def input_schema(m: SkillManifest, bounds: bool = True) -> dict[str, Any]:
    """The tool's input schema (MCP `inputSchema`): no extra fields, required ones listed."""
    props = {name: parameter_schema(p, bounds) for name, p in m.parameters.items()}
    if m.actuating and m.template is not None:
        props["dry_run"] = {
            "type": "boolean",
            "default": False,
            "description": "plan and verify only; return a plan_id for execute_plan",
        }
    return {
        "$schema": DRAFT,
        "type": "object",
        "properties": props,
        "required": [n for n, p in m.parameters.items() if p.required],
        "additionalProperties": False,
    }


FAILURE_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {
        "code": {
            "type": "string",
            "enum": [c.value for c in FailureCode],  # declared once, in bt_pour.failures
        },
        "stage": {"type": ["string", "null"]},
        "field": {"type": ["string", "null"]},
        "message": {"type": "string"},
        "evidence": {"type": "object"},
    },
    "required": ["code", "message"],
}


def _branch(kind: str, required: list[str], **props: Any) -> dict[str, Any]:
    return {
        "type": "object",
        "properties": {"kind": {"const": kind}, **props},
        "required": ["kind", *required],
        "additionalProperties": False,
    }


_TEXT = {"type": "string", "minLength": 1}
# What an instruction came to (`resolve_instruction`'s data.decision, `bt-pour resolve --json`): one shape.
DECISION_SCHEMA: dict[str, Any] = {
    "$schema": DRAFT,
    "oneOf": [
        _branch(
            "task",
            ["target", "pour"],
            source={"type": ["string", "null"]},
            sources={"type": "array", "items": {"type": "string"}},
            target={"type": ["string", "null"]},
            pour={"type": "boolean"},
            tilt_deg={"type": "number"},
            duration_s={"type": "number"},
        ),
        _branch(
            "clarify",
            ["question", "candidates"],
            question=_TEXT,
            candidates={"type": "array", "items": {"type": "string"}},
            slot={"type": "string"},
        ),
        _branch("unsupported", ["reason"], reason=_TEXT),
        _branch("failure", ["code", "reason"], code=_TEXT, reason=_TEXT),  # the resolver could not decide
    ],
}


def output_schema(m: SkillManifest) -> dict[str, Any]:
    """The structured result every call of this tool returns (MCP `outputSchema`)."""
    props: dict[str, Any] = {
        "ok": {"type": "boolean"},
        "tool": {"type": "string", "const": m.name},
        "failure": FAILURE_SCHEMA,
        "scene_revision": {"type": "string"},
    }
    if m.actuating:
        props |= {
            "executed": {"type": "boolean"},
            "plan_id": {"type": "string"},
            "summary": {"type": "object", "description": "stages, duration_s, min_clearance_m, verification"},
            "stages": {"type": "array", "items": {"type": "object"}},
            "planning_time_s": {"type": "number"},
            "execution_time_s": {"type": "number"},
            "trajectory_sha256": {"type": "string"},
            "feedback": {
                "type": "object",
                "description": "what the backend measured: grasps held, drops, releases, where the material went",
            },
        }
    elif m.handler == "resolve_instruction":
        # What clients may rely on (the required fields of each kind); the strict form, with no other
        # fields, is DECISION_SCHEMA itself, held by the tests, so a new field cannot break a client.
        decision = {
            "oneOf": [{k: v for k, v in b.items() if k != "additionalProperties"} for b in DECISION_SCHEMA["oneOf"]]
        }
        props["data"] = {"type": "object", "properties": {"decision": decision, "questions": {"type": "array"}}}
    else:
        props["data"] = {"type": "object"}
    return {"$schema": DRAFT, "type": "object", "properties": props, "required": ["ok", "tool"]}


def arguments_model(m: SkillManifest) -> type[BaseModel]:
    """A pydantic model of the tool's arguments for in-process calls (same bounds, no extra fields)."""
    fields: dict[str, Any] = {}
    for name, p in m.parameters.items():
        kw: dict[str, Any] = {"description": p.description or None}
        for key, pyd in (
            ("minimum", "ge"),
            ("maximum", "le"),
            ("exclusive_minimum", "gt"),
            ("exclusive_maximum", "lt"),
        ):
            if getattr(p, key) is not None:
                kw[pyd] = getattr(p, key)
        if p.string_bound is not None and p.type != "array":
            kw["max_length"] = p.string_bound
        typ = _PY_TYPES[p.type] if p.type != "array" else list[_item_type(p)]
        if p.type == "array":
            kw["max_length"] = p.max_items
        if p.required:
            fields[name] = (typ, Field(..., **kw))
        else:
            fields[name] = (typ | None, Field(p.default, **kw))
    if m.actuating and m.template is not None:
        fields["dry_run"] = (bool, Field(False))
    model = create_model(f"{m.name.title().replace('_', '')}Arguments", __config__=ConfigDict(extra="forbid"), **fields)
    model.__doc__ = m.description
    return model


def _item_type(p: ParameterSpec) -> Any:
    """An array parameter's item type for pydantic, with the items' string bound."""
    from typing import Annotated

    base = _PY_TYPES[p.items]  # type: ignore[index]
    return Annotated[base, Field(max_length=p.string_bound)] if p.string_bound is not None else base
