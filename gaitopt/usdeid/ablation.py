"""One-at-a-time ablations of the reconstruction's choices, each a scenario override.

``python -m gaitopt.usdeid.ablation SCENARIO --out DIR [--speeds 1.55]`` runs the scenario once
per variant below (sequentially; each into ``DIR/<variant>/``) and writes ``ablation.json`` and
``ablation.md``: stop reason, KKT error, violation, both MSE definitions, time per variant. The
variants change one choice of ``docs/usdeid.md`` at a time from the scenario's defaults.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from gaitopt.usdeid.run import run

__all__ = ["VARIANTS", "ablate", "table"]

# (choice, variant label, overrides); the first row is the default
VARIANTS = (
    ("default", "as shipped", []),
    ("speed rule", "hip mean speed = v", ["timing.speed_rule=hip_mean"]),
    ("speed rule", "nodes span a step (0.76)", ["timing.ssp_fraction=0.76"]),
    ("dependent set", "iliopsoas, vasti, soleus", ["model.dependent=[iliopsoas,vasti,soleus]"]),
    ("dependent set", "glutei, vasti, tib. ant.",
     ["model.dependent=[glutei,vasti,tibialis_anterior]"]),
    ("cost exponent", "n = 2", ["cost.exponent=2"]),
    ("cost exponent", "n = 10", ["cost.exponent=10"]),
    ("posture tolerance", "2 deg", ["constraints.posture_tol_deg=2"]),
    ("posture tolerance", "10 deg", ["constraints.posture_tol_deg=10"]),
    ("harmonics", "K = 3", ["fourier.harmonics=3"]),
    ("harmonics", "K = 7", ["fourier.harmonics=7"]),
)


def _row(choice: str, label: str, over: list, r: dict) -> dict:
    return {"choice": choice, "variant": label, "overrides": over, "speed": r["speed"],
            "stop": r["stop"], "iterations": r["iterations"],
            "inf_du": r.get("kkt", {}).get("inf_du"), "max_violation": r["max_violation"],
            "cost": r["cost"], "seconds": r["seconds"],
            "range": {k: r["mse_angle_overall_pct"] if k == "angles" else r[f"mse_grf_{k}_pct"]
                      for k in ("angles", "ap", "vertical")},
            "relative": {k: r["mse_alt"]["overall" if k == "angles" else f"grf_{k}"]
                         for k in ("angles", "ap", "vertical")}}


def ablate(scenario: Path, out: Path, *, speeds: list[float], default: Path | None = None,
           common: list[str] = (), log=print) -> list[dict]:
    """Run every variant at ``speeds``; returns the table rows (one per variant and speed).

    ``default``: a ``summary.json`` of the unchanged scenario whose rows at ``speeds`` stand
    for the default variant instead of a rerun (the run is deterministic). ``common``:
    overrides applied to every variant (e.g. a lower ``optimizer.max_iter``).
    """
    rows = []
    speed_over = ["speeds=[" + ",".join(str(v) for v in speeds) + "]", *common]
    for i, (choice, label, over) in enumerate(VARIANTS):
        log(f"ablation {i + 1}/{len(VARIANTS)}: {choice}: {label}")
        if not over and default is not None:
            done = json.loads(Path(default).read_text())["speeds"]
            rows += [_row(choice, label, over, r) for r in done if r["speed"] in speeds]
            continue
        summary = run(scenario, overrides=speed_over + over, out_dir=out / f"{i:02d}",
                      log=lambda m: None)
        rows += [_row(choice, label, over, r) for r in summary["speeds"]]
        (out / "ablation.json").write_text(json.dumps(rows, indent=2))
    return rows


def table(rows: list[dict]) -> str:
    """Markdown table of the rows (MSE in %, range / relative definitions)."""
    head = ("| choice | variant | v [m/s] | stop | iter | inf_du | max viol. | angles % "
            "(range / rel.) | Fx % | Fz % | time [s] |\n|---|---|---|---|---|---|---|---|---|---|"
            "---|\n")
    body = ""
    for r in rows:
        mse = [f"{r['range'][k]:.1f} / {r['relative'][k]:.1f}" for k in ("angles", "ap",
                                                                          "vertical")]
        du = "-" if r["inf_du"] is None else f"{r['inf_du']:.1e}"
        body += (f"| {r['choice']} | {r['variant']} | {r['speed']:.2f} | {r['stop']} | "
                 f"{r['iterations']} | {du} | {r['max_violation']:.1e} | {' | '.join(mse)} | "
                 f"{r['seconds']:.0f} |\n")
    return head + body


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gaitopt.usdeid.ablation")
    ap.add_argument("scenario")
    ap.add_argument("--out", required=True)
    ap.add_argument("--speeds", type=float, nargs="+", default=[1.55])
    ap.add_argument("--default", help="summary.json of the unchanged scenario (reused)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override applied to every variant")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = ablate(Path(args.scenario), out, speeds=args.speeds, default=args.default,
                  common=args.set,
                  log=lambda m: print(m, file=sys.stderr, flush=True))
    (out / "ablation.md").write_text(table(rows))
    print(table(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
