"""Plan tickets: a `dry_run` call's verified plan, held for the `execute_plan` of the session that made it.

A ticket runs at most once, only for its own session (another session's ticket is refused as if unknown: its
existence is not told), only before it expires and only on the scene revision it was verified on. At most
`MAX_TICKETS` are held (each holds a whole verified trajectory): expired ones are swept first, then the oldest go.
"""

from __future__ import annotations

import time
import uuid
from dataclasses import dataclass
from typing import Any

from bt_pour.failures import FailureCode, fail
from bt_pour.verify.verifier import VerifiedTrajectory

MAX_TICKETS = 32  # plan tickets held at once; the oldest goes first


@dataclass
class PlanTicket:
    """A verified plan waiting for execute_plan."""

    plan_id: str
    tool: str
    verified: VerifiedTrajectory
    summary: dict[str, Any]
    expires: float
    session: str = "local"  # only the session that made the plan may execute it


class PlanTickets(dict[str, PlanTicket]):
    """The tickets held, by plan id."""

    def issue(self, tool: str, verified: VerifiedTrajectory, summary: dict[str, Any], ttl_s: float,
              session: str) -> PlanTicket:  # fmt: skip
        """Hold a new ticket for `session`, valid for `ttl_s` seconds."""
        ticket = PlanTicket(uuid.uuid4().hex[:16], tool, verified, summary, time.time() + ttl_s, session)
        now = time.time()
        for pid in [p for p, t in self.items() if t.expires < now]:
            del self[pid]
        while len(self) >= MAX_TICKETS:
            del self[min(self, key=lambda p: self[p].expires)]
        self[ticket.plan_id] = ticket
        return ticket

    def take(self, plan_id: str, session: str, revision: Any) -> PlanTicket:
        """The ticket `plan_id` of `session`, removed (it runs once); a FailureError (PreconditionFailed at `plan
        ticket`) if it is unknown, another session's, expired or made on another scene revision."""
        ticket = self.get(plan_id)
        if ticket is not None and ticket.session != session:
            ticket = None  # another session's plan: refused as if unknown (its existence is not told)
        if ticket is None:
            raise fail(
                FailureCode.PreconditionFailed,
                f"no plan {plan_id!r} (unknown, already executed, or the scene was reset)",
                stage="plan ticket",
                field="/plan_id",
            )
        if time.time() > ticket.expires:
            del self[plan_id]
            raise fail(
                FailureCode.PreconditionFailed,
                f"plan {plan_id} expired; plan again",
                stage="plan ticket",
                field="/plan_id",
            )
        if ticket.verified.revision != revision:
            raise fail(
                FailureCode.PreconditionFailed,
                f"the scene changed since plan {plan_id} was made; plan again",
                stage="plan ticket",
                field="/plan_id",
                planned_revision=str(ticket.verified.revision),
                current_revision=str(revision),
            )
        del self[plan_id]
        return ticket
