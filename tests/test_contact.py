"""The hunt_crossley contact option against Hunt-Crossley / Hollars (sphere-on-plane)."""

from __future__ import annotations

import mujoco
import pytest

from gaitopt.model import contact
from gaitopt.model.h1922 import GROUND_CONTACT, HC_CONTACT


def _sphere(c: dict, srf: str | None = None) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_string(contact.sphere_xml(
        c["solref"], c["solimp"], c.get("friction", "0.9 0.9 0.005 0.0001 0.0001"), srf))


def test_hunt_crossley_reference_numbers() -> None:
    assert contact.hc_static_penetration() == pytest.approx(0.00929, abs=2e-5)
    assert float(contact.hc_force(0.00929)) == pytest.approx(contact.HALF_BW_MASS * 9.81, rel=2e-3)
    assert float(contact.hollars_mu(contact.V_T)) == pytest.approx(0.9)
    assert float(contact.hollars_mu(10.0)) == pytest.approx(0.6, abs=2e-3)
    e, _ = contact.hc_drop(0.5)
    assert 0.6 < e < 0.7  # c = 1 s/m dissipates ~56 % of the energy at 0.5 m/s


def test_load_test_penetration_within_20_percent_of_hunt_crossley() -> None:
    pen, fn = contact.load_test(_sphere(HC_CONTACT, HC_CONTACT["solreffriction"]))
    assert fn == pytest.approx(contact.HALF_BW_MASS * 9.81, rel=0.01)
    assert pen == pytest.approx(contact.hc_static_penetration(), rel=0.2)
    # today's default contact is about twice as stiff (README "Contact")
    stiff, _ = contact.load_test(_sphere(GROUND_CONTACT))
    assert stiff < 0.6 * contact.hc_static_penetration()


def test_drop_restitution_matches_c_equal_1_at_heel_strike_speed() -> None:
    m = _sphere(HC_CONTACT, HC_CONTACT["solreffriction"])
    e, peak = contact.drop_test(m, 0.5)
    e_hc, peak_hc = contact.hc_drop(0.5)
    assert e == pytest.approx(e_hc, abs=0.05)
    assert peak == pytest.approx(peak_hc, rel=0.2)


def test_loaded_sphere_creeps_at_the_hollars_slip_speed() -> None:
    m = _sphere(HC_CONTACT, HC_CONTACT["solreffriction"])
    for t in (0.2, 0.5):
        assert contact.slip_test(m, t) == pytest.approx(contact.hollars_slip_speed(t), rel=0.25)
    assert contact.slip_test(m, 1.0) > 0.3  # beyond mu_s the foot slides away
