"""The integrators as data (issue 16, item 5): the tableaux and one step function for all of them.

The shipped tableaux satisfy the order conditions of their methods (Hairer, Norsett & Wanner,
*Solving ODEs I*, sec. II.1-II.2, to 1e-15); a method that is only a new tableau (Kutta's 3/8
rule, a fourth-order method that ringwing does not ship) steps a flight with local errors of
fifth order; the one loop flies every method bit for bit as before (tests/test_regression.py).
"""

from __future__ import annotations

import numpy as np
import pytest

import ringwing as rw
from ringwing.core import layout as lay
from ringwing.core.integrators import rk_step
from ringwing.core.tableaux import DORMAND_PRINCE, RK4, Tableau, _tableau
from ringwing.scenario import Scenario


def _butcher(tableau: Tableau):
    a = tableau.scale[:, None] * tableau.a
    return a, a.sum(axis=1), tableau.b / tableau.divisor


@pytest.mark.parametrize(("tableau", "order"), [(RK4, 4), (DORMAND_PRINCE, 5)])
def test_order_conditions(tableau, order):
    a, c, b = _butcher(tableau)
    # the quadrature conditions sum b c^(q-1) = 1/q up to the order
    for q in range(1, order + 1):
        assert b @ c ** (q - 1) == pytest.approx(1.0 / q, abs=1e-15)
    assert b @ (a @ c) == pytest.approx(1.0 / 6.0, abs=1e-15)  # third order, the tree [[tau]]
    assert b @ (c * (a @ c)) == pytest.approx(1.0 / 8.0, abs=1e-15)  # fourth order
    assert b @ (a @ c**2) == pytest.approx(1.0 / 12.0, abs=1e-15)
    assert b @ (a @ (a @ c)) == pytest.approx(1.0 / 24.0, abs=1e-15)


def test_the_embedded_estimate_of_dormand_prince_is_a_difference_of_two_consistent_steps():
    assert DORMAND_PRINCE.e.sum() == pytest.approx(0.0, abs=1e-16)


def test_a_new_method_is_one_tableau():
    """Kutta's 3/8 rule (Hairer, Norsett & Wanner, table II.1.2), flown by the same rk_step."""
    three_eighths = _tableau(
        a=[[0, 0, 0, 0], [1, 0, 0, 0], [-1.0 / 3.0, 1, 0, 0], [1, -1, 1, 0]],
        scale=[0.0, 1.0 / 3.0, 1.0, 1.0],
        b=[1.0, 3.0, 3.0, 1.0],
        divisor=8.0,
        e=[0.0] * 5,
        order=4,
    )
    scenario = Scenario.resolve(launch=rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, aoa_deg=5.0))
    y0, p, kernel = scenario.y0, scenario.params, scenario.kernel

    def step(tableau, h):
        k = np.empty((tableau.b.size, lay.N_STATE))
        diag = np.empty(lay.N_DIAG)
        assert rw.core.dynamics.rhs(y0, p, kernel, k[0], diag) == lay.OK
        out = np.empty(lay.N_STATE)
        args = (tableau.a, tableau.scale, tableau.b, tableau.divisor)
        assert rk_step(*args, y0, h, p, kernel, k, np.empty(lay.N_STATE), out, diag) == lay.OK
        return out

    errors = []
    for h in (0.08, 0.04):
        reference = y0
        for _ in range(64):  # the same interval in 64 classical RK4 steps: a far smaller error
            reference = _rk4_from(reference, h / 64, p, kernel)
        errors.append(np.max(np.abs(step(three_eighths, h)[:6] - reference[:6])))
    # a local error of fifth order: halving h divides it by about 2^5 = 32 (measured: 28.9)
    assert 20 < errors[0] / errors[1] < 45, errors


def _rk4_from(y, h, p, kernel):
    """One classical RK4 step from ``y`` (the reference of the convergence test)."""
    k = np.empty((RK4.b.size, lay.N_STATE))
    diag = np.empty(lay.N_DIAG)
    rw.core.dynamics.rhs(y, p, kernel, k[0], diag)
    out = np.empty(lay.N_STATE)
    rk_step(RK4.a, RK4.scale, RK4.b, RK4.divisor, y, h, p, kernel, k, np.empty(lay.N_STATE), out, diag)
    return out


def test_a_malformed_tableau_is_refused():
    with pytest.raises(ValueError, match="strictly lower triangular"):
        _tableau(a=[[1, 0], [1, 0]], scale=[0, 1], b=[0.5, 0.5], divisor=1.0, e=[0, 0, 0], order=2)
