# The scripted machines' pour table: the tilt and hold a careful engineer sets per material class. The values are
# the pour skill's documented class values (skills/pour.yaml: liquid 100 deg / 1.5 s, granular 130 deg / 2.5 s,
# discrete 120 deg / 2 s); a test keeps them equal to the planner's material profiles, so a change there is
# re-authored here on purpose, never drifts.
liquid:   {tilt_deg: 100, duration_s: 1.5}
granular: {tilt_deg: 130, duration_s: 2.5}
discrete: {tilt_deg: 120, duration_s: 2}
