"""Paths the tests share: the checkout, the shipped scenario and the shipped gaits."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# the shipped stage-9 gait's scenario: rigid tendons (the default model is compliant)
SCENARIO = ROOT / "scenarios" / "h1922_rigid.yaml"
SCONE_PAR = ROOT / "scenarios" / "init" / "H1922GaitRS2Hfd5.par"
# the shipped walking result of the rigid model (README.md)
SHIPPED = ROOT / "results" / "h1922_gait" / "stage9_10s"
