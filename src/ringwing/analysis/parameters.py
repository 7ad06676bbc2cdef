"""The parameters a study may vary, their units, domains and the paper's uncertainties.

A study names parameters (``"speed"``, ``"angle"``, ``"com"``, ``"cop"``...)
and gives arrays of values in the units of :data:`PARAMETERS` (m/s, degrees,
Hz, m, kg; the aerodynamic scale factors are 1 at the nominal model).
:func:`batch_inputs` turns a nominal ring, launch and air plus those arrays
into the arrays the compiled batch engine flies.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..bodies import Body, Ring
from ..core import layout as lay
from ..launch import Environment, Launch, initial_states


@dataclass(frozen=True)
class Parameter:
    """One variable of a study."""

    name: str
    column: str  #: column name in result tables (with the unit)
    unit: str
    description: str
    low: float  #: allowed values are > low (or >= low when closed)
    high: float  #: and < high
    closed_low: bool = False
    closed_high: bool = False

    def check(self, values: np.ndarray) -> np.ndarray:
        """Raise a ValueError naming the parameter and the first value outside its domain."""
        values = np.asarray(values, dtype=float)
        bad = ~np.isfinite(values)
        bad |= (values < self.low) if self.closed_low else (values <= self.low)
        bad |= (values > self.high) if self.closed_high else (values >= self.high)
        if bad.any():
            first = values[np.argmax(bad)] if values.ndim else float(values)
            low = "[" if self.closed_low else "("
            high = "]" if self.closed_high else ")"
            raise ValueError(
                f"{self.name}: {float(first)!r} {self.unit} is outside the allowed range "
                f"{low}{self.low:g}, {self.high:g}{high} {self.unit}"
            )
        return values


_INF = math.inf
#: Everything a study can vary.  Angles in degrees and spin in Hz, as on the command line.
PARAMETERS = {
    p.name: p
    for p in (
        Parameter("speed", "speed_m_s", "m/s", "launch speed", 0.0, _INF),
        Parameter("angle", "angle_deg", "deg", "launch angle", -90.0, 90.0),
        Parameter("spin", "spin_hz", "Hz", "spin rate", 0.0, _INF),
        Parameter("height", "height_m", "m", "tip height at release", 0.0, _INF),
        Parameter("aoa", "aoa_deg", "deg", "initial angle of attack", -90.0, 90.0),
        Parameter("heading", "heading_deg", "deg", "launch heading", -180.0, 180.0, closed_high=True),
        Parameter("mass", "mass_kg", "kg", "ring mass", 0.0, _INF),
        Parameter("com", "com_m", "m", "centre of mass behind the leading edge", 0.0, _INF),
        Parameter("thickness", "thickness_m", "m", "wall thickness at the leading edge", 0.0, _INF),
        Parameter("gravity", "gravity_m_s2", "m/s^2", "gravitational acceleration", 0.0, _INF),
        Parameter("density", "density_kg_m3", "kg/m^3", "air density", 0.0, _INF),
        Parameter("cl", "cl_scale", "x", "lift coefficient scale", 0.0, _INF, closed_low=True),
        Parameter("cd", "cd_scale", "x", "drag coefficient scale", 0.0, _INF, closed_low=True),
        Parameter("cop", "cop_scale", "x", "centre-of-pressure distance scale", 0.0, _INF, closed_low=True),
        Parameter("shear", "shear_scale", "x", "wall shear stress scale", 0.0, _INF, closed_low=True),
    )
}

#: Parameters whose uncertainty is relative (a fraction of the nominal 1).
SCALE_PARAMETERS = ("cl", "cd", "cop", "shear")


def parameter(name: str) -> Parameter:
    """The :class:`Parameter` called ``name``, or a ValueError listing the allowed names."""
    if name not in PARAMETERS:
        raise ValueError(f"parameter: {name!r} is not known; allowed: {', '.join(PARAMETERS)}")
    return PARAMETERS[name]


#: The paper's one-sigma uncertainties for launch 1 (section 'Detailed Results
#: for a single Launch'): measured launch values, ring and g, and the CFD
#: margins chosen from the mesh study (tab:MeshStudy).  The paper lists the
#: ring thickness as uncertain without a value: 0.05 mm (caliper resolution)
#: is our assumption.  Scale factors are relative: 0.01 = 1 %.
PAPER_UNCERTAINTY = {
    "speed": 0.21,
    "angle": 0.34,
    "spin": 0.4,
    "mass": 0.16e-3,
    "com": 0.1e-3,
    "height": 0.01,
    "gravity": 0.02,
    "thickness": 0.05e-3,
    "shear": 0.15,
}
PAPER_CFD_UNCERTAINTY = {
    "k-omega-sst": {"cl": 0.01, "cd": 0.01, "cop": 0.05},
    "transition-sst": {"cl": 0.02, "cd": 0.02, "cop": 0.08},
}


def paper_uncertainties(aero: str = "k-omega-sst") -> dict[str, float]:
    """The paper's uncertainties for launch 1 with the CFD margins of ``aero``.

    For a model other than the two turbulence models the CFD margins of
    k-omega-SST are used.
    """
    cfd = PAPER_CFD_UNCERTAINTY.get(
        aero if isinstance(aero, str) else "", PAPER_CFD_UNCERTAINTY["k-omega-sst"]
    )
    return {**PAPER_UNCERTAINTY, **cfd}


def nominal_values(ring: Ring | Body, launch: Launch, env: Environment) -> dict[str, float]:
    """The value of every parameter for the nominal flight, in the units of :data:`PARAMETERS`."""
    body = ring.body() if isinstance(ring, Ring) else ring
    values = {
        "speed": launch.speed,
        "angle": launch.angle_deg,
        "spin": launch.spin_hz,
        "height": launch.height,
        "aoa": launch.aoa_deg,
        "heading": launch.heading_deg,
        "mass": body.mass,
        "com": body.com_from_nose,
        "gravity": env.gravity,
        "density": env.density,
        "cl": 1.0,
        "cd": 1.0,
        "cop": 1.0,
        "shear": 1.0,
    }
    if isinstance(ring, Ring):
        values["thickness"] = ring.thickness
    return values


def batch_inputs(ring: Ring | Body, launch: Launch, env: Environment, values: dict, *, aero_on: bool = True):
    """Arrays for :func:`ringwing.core.batch.fly_batch` from nominal objects and varied values.

    Parameters
    ----------
    ring : Ring or Body
        Nominal body; ``thickness`` can only vary for a :class:`Ring`.
    launch, env
        Nominal launch and air.
    values : dict
        Parameter name -> array of length ``n`` (or a scalar), in the units
        of :data:`PARAMETERS`; parameters not named keep their nominal value.
    aero_on : bool
        False for the reference parabola.

    Returns
    -------
    y0s : ndarray, shape (n, 9)
    params : ndarray, shape (n, N_PARAMS)
    headings : ndarray, shape (n,)
        Launch headings, rad.
    """
    for name in values:
        parameter(name)
    if "thickness" in values and not isinstance(ring, Ring):
        raise ValueError("thickness: only a Ring has a wall thickness to vary")
    arrays = {name: np.atleast_1d(np.asarray(v, dtype=float)) for name, v in values.items()}
    n = max((a.size for a in arrays.values()), default=1)
    for name, a in arrays.items():
        if a.ndim != 1 or a.size not in (1, n):
            raise ValueError(f"{name}: {a.size} values given, but other parameters have {n}")
        PARAMETERS[name].check(a)
    nominal = nominal_values(ring, launch, env)
    v = {
        name: np.broadcast_to(arrays.get(name, nominal.get(name, 0.0)), (n,)).astype(float)
        for name in nominal
    }

    body = ring.body() if isinstance(ring, Ring) else ring
    if isinstance(ring, Ring):
        outer = ring.outer_radius
        too_thick = v["thickness"] >= outer
        if too_thick.any():
            bad = float(v["thickness"][np.argmax(too_thick)])
            raise ValueError(f"thickness: {bad!r} m is not below the outer radius {outer!r} m")
        inner = outer - v["thickness"]
        inertia = 0.5 * v["mass"] * (inner**2 + outer**2)
        wetted = 2 * math.pi * (outer + inner) * ring.chord_mean
    else:
        # the same body with another mass: the same radius of gyration
        inertia = body.spin_inertia * v["mass"] / body.mass
        wetted = np.full(n, body.wetted_area)
    outside = (v["com"] <= 0.0) | (v["com"] >= body.length)
    if outside.any():
        bad = float(v["com"][np.argmax(outside)])
        raise ValueError(f"com: {bad!r} m is outside the body; it must lie in (0, {body.length!r}) m")

    params = np.zeros((n, lay.N_PARAMS))
    params[:, lay.MASS] = v["mass"]
    params[:, lay.SPIN_INERTIA] = inertia
    params[:, lay.X_COM] = v["com"]
    params[:, lay.SPIN_RADIUS] = body.spin_radius
    params[:, lay.WETTED_AREA] = wetted
    params[:, lay.RHO] = v["density"]
    params[:, lay.NU] = env.dynamic_viscosity / v["density"]
    params[:, lay.GRAVITY] = v["gravity"]
    params[:, lay.SPIN_SIGN] = launch.spin_sign
    params[:, lay.CL_SCALE] = v["cl"]
    params[:, lay.CD_SCALE] = v["cd"]
    params[:, lay.COP_SCALE] = v["cop"]
    params[:, lay.SHEAR_SCALE] = v["shear"]
    params[:, lay.AERO_ON] = 1.0 if aero_on else 0.0
    headings = np.radians(v["heading"])
    y0s = initial_states(
        v["speed"],
        np.radians(v["angle"]),
        2 * math.pi * v["spin"],
        v["height"],
        np.radians(v["aoa"]),
        headings,
        launch.spin_sign,
        v["com"],
        inertia,
    )
    return np.ascontiguousarray(y0s), params, np.ascontiguousarray(headings)
