"""The off-axis springs of model option `off_axis: springs` (the knee and the ankle) or
`off_axis: ankle` (the ankle alone) (gaitopt.model.h1922; docs/physics.md, "Off-axis springs").

Hyfydy's knee and ankle are 3-axis joints whose off-axis limits are 0..0, so they turn
about the forward (rx: adduction, varus at the knee, inversion at the ankle) and the long
(ry: internal rotation) axes against joint_limit_stiffness, 500 Nm/rad (docs/facts.md
section 1.3; option `off_axis_stiffness`). Here each is a hinge with a spring about 0,
positive as the hip's adduction and rotation on both sides. MuJoCo's spring is explicit
and the foot is light about its long axis, so each hinge also has a damping that Hyfydy's
error-controlled integrator does not need (implicit in `implicitfast`; without it 1000
Nm/rad diverges at 2.5 ms).
"""

from __future__ import annotations

from gaitopt.model.mjcf import hinge

__all__ = ["OFF_AXIS", "OFF_AXIS_DAMPING", "off_axis_hinges"]

OFF_AXIS = ("rx", "ry")
OFF_AXIS_DAMPING = 2.0  # Nm s/rad


def off_axis_hinges(joint: str, s: str, stiffness: dict | None, pad: str) -> str:
    """The MJCF lines of `joint`'s off-axis hinges on side s, each after a newline and pad,
    at ``stiffness[joint]``; nothing for a joint not in it (H1922's hinge)."""
    if not stiffness or joint not in stiffness:
        return ""
    stiffness = stiffness[joint]
    sign = 1.0 if s == "r" else -1.0
    axes = {"rx": (sign, 0, 0), "ry": (0, 0, sign)}
    return "".join(
        f"\n{pad}" + hinge(f"{joint}_{a}_{s}", axes[a], stiffness=f"{stiffness:g}", springref=0,
                           damping=f"{OFF_AXIS_DAMPING:g}")
        for a in OFF_AXIS)
