"""The H1922 model's named options (scenario `model: {name: h1922, ...}`; docs/physics.md)
and their check: the choices, the numeric ranges and the options that need another's value.
"""

from __future__ import annotations

__all__ = ["NEEDS", "OPTIONS", "RIGID", "SCALES", "check_options"]

# Named model options (scenario `model: {name: h1922, muscles: ..., contact: ...}`); the
# first value of each is the default: Hyfydy-like physics (docs/physics.md). The shipped
# rigid-tendon results pin `{muscles: rigid, contact: mujoco}`.
OPTIONS = {"muscles": ("compliant", "rigid"), "contact": ("hunt_crossley", "mujoco"),
           "activation": ("opensim", "hyfydy"), "toes": ("none", "mtp"),
           "off_axis": ("none", "springs", "ankle"), "glut_med_wrap": ("none", "cylinder")}
RIGID = {"name": "h1922", "muscles": "rigid", "contact": "mujoco"}  # the first model
# Named numeric options: (default, lowest, highest). `glut_med_strength` (issue 36's abductor
# arm) scales glut_med's max isometric force (1.5: the abductors' capacity from 1.52x to about
# 2.3x the reference's peak hip abduction moment); its fibre damping and muscle mass follow.
# `knee_limit_deg`: where the knee's extension limit spring begins, in degrees of flexion,
# H1922's 3 (h1922.LIMITS' knee_angle is this default) or the study's text's 5.
# `off_axis_stiffness`: off_axis.py. `activation_mix`: the share of Hyfydy's activation law
# blended into OpenSim's (muscle.py). `slack_speed`: while its tendon is slack, a fibre
# shortens towards the path at least at this share of v_max, never past it (muscle.py); 0:
# the damped fibre alone, as OpenSim's Millard2012EquilibriumMuscle, whose unloaded inactive
# fibre shortens at about 0.07 v_max and so lags a fast-shortening path.
SCALES = {"glut_med_strength": (1.0, 0.5, 2.0), "knee_limit_deg": (3.0, 0.0, 10.0),
          "mtp_stiffness": (25.0, 1.0, 300.0), "off_axis_stiffness": (500.0, 50.0, 2000.0),
          "activation_mix": (0.0, 0.0, 1.0), "slack_speed": (0.0, 0.0, 1.0)}
# a numeric option that only an option's other values give a meaning: (option, why)
NEEDS = {"mtp_stiffness": ("toes", "H1922's foot has no MTP joint"),
         "off_axis_stiffness": ("off_axis", "H1922's knee and ankle are hinges without it")}


def check_options(options: dict[str, str | float], where: str = "model"
                  ) -> dict[str, str | float]:
    """Fill in defaults; an unknown option or value raises ValueError naming the choices."""
    out: dict = {k: v[0] for k, v in (OPTIONS | SCALES).items()}
    for k, v in options.items():
        if k in SCALES:
            lo, hi = SCALES[k][1:]
            if isinstance(v, bool) or not isinstance(v, int | float) or not lo <= v <= hi:
                raise ValueError(f"{where}.{k}: expected a number in [{lo:g}, {hi:g}], "
                                 f"got {v!r}")
            out[k] = float(v)
            continue
        if k not in OPTIONS:
            raise ValueError(f"{where}.{k}: unknown model option "
                             f"(valid: {', '.join(OPTIONS | SCALES)})")
        if v not in OPTIONS[k]:
            raise ValueError(f"{where}.{k}: unknown value '{v}' (valid: {', '.join(OPTIONS[k])})")
        out[k] = v
    for k, (option, why) in NEEDS.items():  # named, even at its default
        if k in options and out[option] == OPTIONS[option][0]:
            raise ValueError(f"{where}.{k}: needs {option}: {' or '.join(OPTIONS[option][1:])} "
                             f"({why})")
    if out["activation"] != "opensim" and out["muscles"] != "compliant":
        raise ValueError(f"{where}.activation: '{out['activation']}' needs muscles: compliant "
                         "(MuJoCo's rigid muscle has OpenSim's activation law)")
    if out["slack_speed"] and out["muscles"] != "compliant":
        raise ValueError(f"{where}.slack_speed: needs muscles: compliant (a rigid tendon is "
                         "never slack)")
    if out["activation_mix"] and (out["muscles"], out["activation"]) != ("compliant", "opensim"):
        raise ValueError(f"{where}.activation_mix: needs muscles: compliant and activation: "
                         "opensim (it blends OpenSim's law into Hyfydy's)")
    return out
