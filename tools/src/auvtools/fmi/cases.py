"""The paper's disturbance and its four cases, as start values with the
selectors by name (`auvtools.fmi.selectors` gives their Integers)."""

# The paper's constant body-frame disturbance: surge N, sway N, yaw N m.
PAPER_DISTURBANCE = {"tau_dis_u": 5.0, "tau_dis_v": 5.0, "tau_dis_r": 2.0}

# The paper's law on its two trajectories, without and with the disturbance.
PAPER_CASES = {
    "circle": {"scenario": "circle", "controller": "backstepping"},
    "circle_disturbed": {"scenario": "circle", "controller": "backstepping", **PAPER_DISTURBANCE},
    "sinusoid": {"scenario": "sinusoid", "controller": "backstepping"},
    "sinusoid_disturbed": {"scenario": "sinusoid", "controller": "backstepping", **PAPER_DISTURBANCE},
}

# How the tools print the cases.
PAPER_LABELS = {
    "circle": "circle",
    "circle_disturbed": "circle + disturbance",
    "sinusoid": "sinusoid",
    "sinusoid_disturbed": "sinusoid + disturbance",
}
