"""The robustness check as a figure: the fraction of noise draws still walking over time."""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure

from gaitopt.robustness import RobustnessResult, survival

__all__ = ["survival_figure"]

LABELS = {"motor_noise": "motor noise", "param_noise": "parameter noise"}


def survival_figure(checks: dict[str, RobustnessResult], path: Path, title: str) -> Path:
    """Survival curves of the noisy checks of `gaitopt.robustness.standard_checks`, the long
    noise-free run's fall (if any) marked; written to ``path`` (PNG)."""
    fig = Figure(figsize=(6.4, 3.8), layout="constrained")
    ax = fig.add_subplot()
    for key, what in LABELS.items():
        r = checks[key]
        t, frac = survival(r)
        pct = 100 * max(r.motor_noise, r.param_noise)
        ax.step(t, frac, where="post", label=f"{what} {pct:g} %: {int(r.walked.sum())} of "
                f"{len(r.walked)} walk {r.duration:g} s")
    long = checks["long"]
    if not long.walked[0]:
        ax.axvline(long.end_time[0], color="0.4", ls="--",
                   label=f"no noise: falls at {long.end_time[0]:.2f} s")
    else:
        ax.plot([], [], " ", label=f"no noise: walks {long.duration:g} s")
    ax.set(xlabel="time [s]", ylabel="fraction of draws walking", ylim=(-0.03, 1.03),
           title=title)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left", fontsize=8)
    fig.savefig(path, dpi=110)
    return path
