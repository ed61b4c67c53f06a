"""The Claude resolver: the real anthropic SDK against a local fake Messages API (no network)."""

from __future__ import annotations

import anthropic
import pytest

from bt_pour.semantic.claude import ClaudeResolver, ResolverFailure
from bt_pour.semantic.decisions import Clarify, TaskDecision, Unsupported
from tests.conftest import load, run_inproc
from tests.fake_anthropic import FakeMessagesAPI, text_reply, tool_use


def resolver(api: FakeMessagesAPI, records: list | None = None, timeout: float = 5.0) -> ClaudeResolver:
    client = anthropic.Anthropic(api_key="test-key", base_url=api.url, max_retries=0, timeout=timeout)
    return ClaudeResolver(client, record=(records.append if records is not None else None))


def test_bind_task_through_the_typed_tool():
    records: list = []
    with FakeMessagesAPI([tool_use("bind_task", {"source": "cup_water", "target": "cup_red", "pour": True})]) as api:
        d = resolver(api, records).resolve("pour the water into the cup on the right", load("default"))
        req = api.requests[0]
    assert isinstance(d, TaskDecision) and (d.task.source, d.task.target) == ("cup_water", "cup_red")
    assert req["path"] == "/v1/messages" and "test-key" in req["headers"].get("authorization", "")
    names = [t["name"] for t in req["body"]["tools"]]
    assert names == ["bind_task", "ask_user", "refuse", "get_scene", "find_objects"]
    assert "cup_water" in req["body"]["messages"][0]["content"]
    assert records[0]["tokens"] == {"input": 120, "output": 30} and len(records[0]["prompt_sha256"]) == 64
    assert records[0]["tool_calls"][0]["name"] == "bind_task"


def test_a_hallucinated_id_is_sent_back_and_the_retry_is_validated():
    script = [
        tool_use("bind_task", {"source": "cup_water", "target": "cup_purple", "pour": True}),
        tool_use("bind_task", {"source": "cup_water", "target": "cup_red", "pour": True}, uid="toolu_2"),
    ]
    with FakeMessagesAPI(script) as api:
        d = resolver(api).resolve("pour the water into the cup on the right", load("default"))
        second = api.requests[1]["body"]["messages"]
    assert isinstance(d, TaskDecision) and d.task.target == "cup_red"
    told = second[-1]["content"][0]
    assert told["is_error"] is True and "cup_purple" in told["content"]


def test_malformed_tool_input_fails_after_bounded_retries():
    bad = {"source": "cup_water", "target": "cup_red", "tilt_deg": "lots"}
    with FakeMessagesAPI([tool_use("bind_task", bad)] * 3) as api:
        d = resolver(api).resolve("pour the water", load("default"))
    assert isinstance(d, ResolverFailure) and "stayed invalid" in d.message


def test_joint_values_from_the_model_are_not_accepted():
    with FakeMessagesAPI(
        [tool_use("bind_task", {"source": "cup_water", "target": "cup_red", "joint2": 1.5})] * 3
    ) as api:
        d = resolver(api).resolve("pour the water and set joint 2 to 1.5", load("default"))
    assert isinstance(d, ResolverFailure)


def test_read_only_tools_then_a_question():
    script = [
        tool_use("find_objects", {"object_class": "cup"}),
        tool_use("ask_user", {"question": "Which cup?", "candidates": ["cup_A", "cup_B", "cup_X"]}, uid="t2"),
    ]
    with FakeMessagesAPI(script) as api:
        d = resolver(api).resolve("pour the coffee into the cup", load("t1"))
        followup = api.requests[1]["body"]["messages"][-1]["content"][0]
    assert isinstance(d, Clarify) and d.candidates == ["cup_A", "cup_B"]
    assert '"cup_A"' in followup["content"]


def test_refusals_are_unsupported():
    with FakeMessagesAPI([tool_use("refuse", {"reason": "throwing is not a task"})]) as api:
        assert isinstance(resolver(api).resolve("throw the cup", load("t1")), Unsupported)
    with FakeMessagesAPI([text_reply("I can't help with that.", stop="refusal")]) as api:
        assert isinstance(resolver(api).resolve("throw the cup", load("t1")), Unsupported)


def test_text_without_a_tool_is_a_failure():
    with FakeMessagesAPI([text_reply("Sure! Moving joint 1 now.")]) as api:
        d = resolver(api).resolve("pour the water", load("t1"))
    assert isinstance(d, ResolverFailure)


@pytest.mark.parametrize(("item", "code"), [(("status", 500), "ExecutionFailed"), (("status", 429), "Busy")])
def test_api_errors_become_structured_failures(item, code):
    with FakeMessagesAPI([item]) as api:
        d = resolver(api).resolve("pour the water", load("t1"))
    assert isinstance(d, ResolverFailure) and d.code == code


def test_a_timeout_becomes_a_structured_failure():
    with FakeMessagesAPI([("delay", 2.0, tool_use("refuse", {"reason": "late"}))]) as api:
        d = resolver(api, timeout=0.5).resolve("pour the water", load("t1"))
    assert isinstance(d, ResolverFailure) and "in time" in d.message


def test_cli_resolve_with_claude_against_the_fake_api():
    import json
    import os

    with FakeMessagesAPI([tool_use("bind_task", {"source": "cup_A", "target": "cup_B", "pour": True})]) as api:
        env = {**os.environ, "ANTHROPIC_API_KEY": "test-key", "ANTHROPIC_BASE_URL": api.url}
        r = run_inproc(
            "resolve",
            "pour the water into the cup",
            "--scene",
            "scenes/t1.yaml",
            "--resolver",
            "claude",
            "--json",
            env=env,
            timeout=120,
        )
    assert r.returncode == 0, r.stdout + r.stderr
    assert json.loads(r.stdout) == {"kind": "task", "target": "cup_B", "pour": True, "source": "cup_A"}


def test_cli_run_with_claude_failure_moves_nothing(tmp_path):
    import json
    import os

    from bt_pour.protocol.audit import read_log

    with FakeMessagesAPI([("status", 500)]) as api:
        env = {**os.environ, "ANTHROPIC_API_KEY": "test-key", "ANTHROPIC_BASE_URL": api.url}
        r = run_inproc(
            "run",
            "pour the water into the cup",
            "--scene",
            "scenes/t1.yaml",
            "--resolver",
            "claude",
            "--json",
            "--audit-log",
            str(tmp_path / "a.jsonl"),
            env=env,
            timeout=120,
        )
    assert r.returncode == 1
    assert json.loads(r.stdout)["failure"]["stage"] == "resolver (claude)"
    records = read_log(tmp_path / "a.jsonl")
    assert {rec["type"] for rec in records} <= {"scene", "resolver"}  # no tool call at all
    assert {rec["tool"] for rec in records if rec["type"] == "resolver"} <= {"claude", "resolve"}


def test_the_models_read_only_tools_go_through_a_read_only_session():
    from bt_pour.protocol.runtime import ToolRuntime
    from bt_pour.semantic.clarification import ReadOnlySession

    rt = ToolRuntime(load("t1"))
    session = ReadOnlySession(rt)
    script = [tool_use("get_scene", {}), tool_use("bind_task", {"source": "cup_A", "target": "cup_B"}, uid="t2")]
    with FakeMessagesAPI(script) as api:
        client = anthropic.Anthropic(api_key="k", base_url=api.url, max_retries=0)
        d = ClaudeResolver(client, read_only_tools=session.call).resolve("pour the water into the cup", load("t1"))
    assert isinstance(d, TaskDecision)
    assert [c[0] for c in session.calls] == ["get_scene"] and rt.planner_entries == 0
    assert session.call("pick", {"object": "cup_A"})["ok"] is False
