"""The robustness check as a figure: the fraction of noise draws still walking over time."""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure

from gaitopt.tools.robustness import RobustnessResult, survival

__all__ = ["survival_figure"]

LABELS = {"motor_noise": "motor noise", "param_noise": "parameter noise"}


def survival_figure(checks: dict[str, RobustnessResult], path: Path, title: str) -> Path:
    """Survival curves of the noisy checks of `gaitopt.tools.robustness.standard_checks`, the falls
    (if any) of the long noise-free runs at both timesteps marked; written to ``path`` (PNG).
    Checks that were not run are left out."""
    fig = Figure(figsize=(6.4, 3.8), layout="constrained")
    ax = fig.add_subplot()
    for key, what in LABELS.items():
        if key not in checks:
            continue
        r = checks[key]
        t, frac = survival(r)
        pct = 100 * max(r.motor_noise, r.param_noise)
        ax.step(t, frac, where="post", label=f"{what} {pct:g} %: {int(r.walked.sum())} of "
                f"{len(r.walked)} walk {r.duration:g} s")
    for key, ls in (("long", "--"), ("half_timestep", ":")):
        if key not in checks:
            continue
        r = checks[key]
        what = f"no noise, {1e3 * r.timestep:g} ms"
        if not r.walked[0]:
            ax.axvline(r.end_time[0], color="0.4", ls=ls, label=f"{what}: falls at "
                       f"{r.end_time[0]:.2f} s")
        else:
            ax.plot([], [], " ", label=f"{what}: walks {r.duration:g} s")
    ax.set(xlabel="time [s]", ylabel="fraction of draws walking", ylim=(-0.03, 1.03),
           title=title)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left", fontsize=8)
    fig.savefig(path, dpi=110)
    return path
