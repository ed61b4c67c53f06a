"""How each material class is poured (the planner's estimates), and the pour's bounds that follow from them.

Pure data, no numerics: the task state's slot bounds, the skill manifests' ceilings and the pour planner
(`bt_pour.motion.pour`) all read these, and the command line may import them without loading the planner.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from bt_pour.materials import REPOSE, SPILL_MARGIN


@dataclass(frozen=True, kw_only=True)
class PourProfile:
    """How one material class is poured (the planner's estimates, with their reasons)."""

    lip_height: float  # lip above the target's rim while material flows (m)
    design_flow: float | None  # outflow (m^3/s) whose stream's range sets the lip's inset; None: no flow law
    slow_rate: float  # rad/s at most once the material moves, where there is no flow law
    max_tilt: float  # rad
    hold_s: float  # at the last tilt where there is no flow law (with one, the flow model says how long)
    repose: float  # rad: the bulk's surface angle (0 for liquids)
    velocity_coefficient: float  # exit speed = Cv sqrt(2 g h)
    discharge_coefficient: float  # weir Cd
    edge_margin: float  # the stream stays this far inside the target's inner wall (m)
    spill_margin: float = SPILL_MARGIN  # the fast tilt stops this far below the spill angle
    # Lip above the floor of an open target when the source is lowered into it (None: never lowered).
    lowered_lip: float | None = None
    # The flow counts as stopped once the head over the lip has fallen to `stop_head` (m); the hold lasts until
    # then and `hold_margin_s` more.
    stop_head: float = 0.0027
    hold_margin_s: float = 0.2
    # The bulk may hold its surface up to this much steeper than its level (or repose) surface before it flows
    # (rad): the flow schedule is planned for every such lag, in ONSET_STEP steps, and keeps the slowest.
    onset_spread: float = 0.0


# How much steeper than its level surface a liquid fill may hold before it flows (MuJoCo's particles; see below).
LIQUID_ONSET_LAG = math.radians(10)

PROFILES: dict[str, PourProfile] = {
    # 3 cm drop: the stream (head ~7 mm at 25 ml/s, ~0.33 m/s) reaches ~2.6 cm.
    # Past the spill angle the tilt follows the flow model's schedule (`flow_schedule`): as fast as the stream
    # still lands inside the target, the excess a quick tilt leaves standing over the lip included (a rush to
    # 110 deg at the skill's rate with the cup still half full spilled 21-28 % past the target). The fill may
    # hold 10 deg past its level-surface spill angle before it flows (MuJoCo's particles, 13 mm spheres: half of
    # a 60 % fill was still in at 87 deg, 20 deg later than the level surface, the last 10 % at 93 deg, 11 deg
    # later; with no lag planned for, 10-13 % of T1's particles rushed out past 105 deg and overshot the cup).
    # The tilt goes to 90 deg + that lag (100 deg), where even a lagging fill has no capacity left (to 110 deg, as
    # before, took 0.3 s more per pour and landed no more). The flow counts as stopped when the head over the lip is
    # water's capillary length, sqrt(sigma / (rho g)) = 2.7 mm: a thinner stream no longer leaves the lip as a jet;
    # the hold lasts 0.5 s more.
    "liquid": PourProfile(
        lip_height=0.03,
        design_flow=25e-6,
        slow_rate=math.radians(10),
        max_tilt=math.pi / 2 + LIQUID_ONSET_LAG,
        hold_s=1.5,
        repose=REPOSE["liquid"],
        velocity_coefficient=0.9,
        discharge_coefficient=0.62,
        edge_margin=0.008,
        stop_head=0.0027,
        hold_margin_s=0.5,
        onset_spread=LIQUID_ONSET_LAG,
    ),
    # Beans and rice hold their surface at ~32 deg: the cup empties only past 90 + 32 deg.
    # Past 90 + 32 deg nothing holds the grains (the avalanche): at 130 deg the flow has stopped when the tilt
    # arrives. Below that (a tilt asked for) it stops when the excess over the repose surface is one bean thick.
    "granular": PourProfile(
        lip_height=0.03,
        design_flow=30e-6,
        slow_rate=math.radians(30),
        max_tilt=math.radians(130),
        hold_s=2.5,
        repose=REPOSE["granular"],
        velocity_coefficient=0.6,
        discharge_coefficient=0.35,
        edge_margin=0.008,
        stop_head=0.006,
    ),
    # Eggs roll out one by one: low over the rim, a slow tilt, no stream.
    "discrete": PourProfile(
        lip_height=0.012,
        design_flow=None,
        slow_rate=math.radians(20),
        max_tilt=math.radians(120),
        hold_s=2.0,
        repose=0.0,
        velocity_coefficient=0.0,
        discharge_coefficient=0.0,
        edge_margin=0.035,
        lowered_lip=0.03,
    ),
}
PROFILES["none"] = PROFILES["liquid"]

# The pour template's fastest tilt rate (rad/s) when a call names none.
DEFAULT_OMEGA_MAX = math.radians(60.0)
# The verifier's pour bounds: what the robot and the materials allow, whatever a manifest says. Tilt: the
# steepest material tilt (granular, 130 deg: the surface holds at ~32 deg past 90) and 5 deg of margin; rate:
# the pour template's fastest tilt; hold: ten seconds at the final tilt. A manifest may only narrow them (its
# `maximum: ceiling` takes the bound itself), and the task state's slots are bounded by them.
POUR_CEILING: dict[str, float] = {
    "tilt_deg": round(max(math.degrees(p.max_tilt) for p in PROFILES.values()) + 5.0, 6),
    "duration_s": 10.0,
    "max_rate_deg_s": round(math.degrees(DEFAULT_OMEGA_MAX), 6),
}
