"""Aerodynamic models of flying discs: lift, drag and pitching moment over the full angle of attack.

A disc's angle of attack ``alpha`` is the angle between its plane and the airspeed (positive:
the air meets its underside); the flight core measures the angle ``theta`` between the body's
axis, the disc's upper normal, and the airspeed, so ``theta = alpha + 90 deg`` and a disc model
covers ``theta`` from 0 to 180 deg (``alpha`` from -90 to 90 deg) with nothing mirrored.
Conventions (as FrisPy's and shotshaper's, and as Hummel's):

* ``CL`` and ``CD`` on the planform area ``S = pi d^2 / 4``, lift normal to the airspeed in the
  plane of the airspeed and the normal (eq:liftDirection's Gram-Schmidt direction), drag against
  the airspeed;
* ``CM`` on ``S d``, about the centre of mass, positive nose up (about ``v_hat x e_hat``, the
  kernel's moment curve, :mod:`ringwing.core.aerokernel`); the centre of pressure is the centre
  (the moment says where the force acts);
* the gyroscopic core turns a pitching moment into a roll (precession) at ``M / (I omega)``.

Models:

* :meth:`DiscAero.hummel`: Hummel's linear model (S. A. Hummel, *Frisbee flight simulation and
  throw biomechanics*, M.S. thesis, University of California, Davis, 2003), with the
  coefficients FrisPy 2.0.2 uses (``frispy.model.Model``: ``PL0 = 0.33``, ``PLa = 1.9``,
  ``PD0 = 0.18``, ``PDa = 0.69``, ``alpha_0 = 4 deg``, ``PTy0 = -0.082``, ``PTya = 0.43``,
  ``PTzwz = -0.000034`` per rad/s): ``CL = PL0 + PLa alpha``, ``CD = PD0 + PDa (alpha -
  alpha_0)^2``, ``CM = PTy0 + PTya alpha``, and the spin damping ``PTzwz omega`` (a torque ``q S
  d PTzwz omega``); the damping of the axis' roll and pitch rates ``PTxwx = -0.013``, ``PTywy =
  -0.014`` and the roll from the spin ``PTxwz = -0.0017`` (per rad/s; torques ``q S d C w``
  about FrisPy's disc axes, :func:`ringwing.core.dynamics._disc_damping`).  The linear forms are
  FrisPy's over every angle; they were fitted near the angles of a flat throw, and beyond about
  30 deg they are extrapolations.
* :meth:`DiscAero.from_shotshaper`: the tables of a shotshaper disc file (YAML: ``diameter``,
  ``J_xy``, ``J_z``, ``alpha`` in degrees from -90 to 90, ``Cl``, ``Cd``, ``Cm``), interpolated
  linearly as shotshaper does (``scipy.interpolate.interp1d(kind="linear")``).
* :meth:`DiscAero.from_samples`: any table of ``alpha_deg, CL, CD, CM`` (our CSV, docs/discs.md).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ringwing._validation import show
from ringwing.errors import InputError

from .base import AeroModel

#: FrisPy 2.0.2's coefficients of Hummel's linear model (``frispy.model.Model``).
HUMMEL = {
    "PL0": 0.33,
    "PLa": 1.9,
    "PD0": 0.18,
    "PDa": 0.69,
    "alpha_0_deg": 4.0,
    "PTxwx": -0.013,
    "PTxwz": -0.0017,
    "PTy0": -0.082,
    "PTya": 0.43,
    "PTywy": -0.014,
    "PTzwz": -0.000034,
}
#: The diameter of FrisPy's default disc, a Discraft Ultrastar: its area 0.058556 m^2.
ULTRASTAR_DIAMETER = 2.0 * math.sqrt(0.058556 / math.pi)
INTERPOLATIONS = ("linear", "pchip")


def _column(name: str, values, n: int | None = None) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.ndim != 1 or array.size < 2 or (n is not None and array.size != n):
        size = f"{n} values (one per angle)" if n is not None else "at least 2 values"
        raise InputError(name, f"{array.size} values given; {size} are required", value=array.size)
    bad = ~np.isfinite(array)
    if bad.any():
        i = int(np.argmax(bad))
        raise InputError(
            name, f"value {i + 1} is {float(array[i])!r}; finite numbers are required", value=float(array[i])
        )
    return array


class DiscAero(AeroModel):
    """Lift, drag and pitching moment of a flying disc over ``alpha`` from -90 to 90 deg.

    Make one with :meth:`hummel`, :meth:`from_shotshaper` or :meth:`from_samples`.  Its angle is
    the core's ``theta = alpha + pi/2`` (the module docstring); :meth:`coefficients` takes
    ``alpha``.

    Attributes
    ----------
    diameter : float
        m; the reference length of ``CM``.
    disc_damping : tuple of 3 floats
        Roll damping, pitch damping and roll from the spin, m s (Hummel's ``PTxwx d``, ``PTywy
        d``, ``PTxwz d``); zeros for a table without them.
    spin_damping : float
        ``k`` of the spin's damping torque ``q S k omega`` (m s; Hummel's ``-PTzwz d``), 0 for a
        table without one.  With one, the wall shear of the ring's spin decay is off (the
        damping is the whole of it); without, the laminar wall shear on both faces decays the
        spin.
    source : str
        Where the numbers come from.
    """

    beyond_90 = "stop"  # theta covers 0 to 180 deg: nothing is mirrored

    def __init__(
        self,
        name,
        breaks,
        cl_coef,
        cd_coef,
        cm_coef,
        diameter,
        *,
        spin_damping=0.0,
        disc_damping=(0.0, 0.0, 0.0),
        source="",
    ):
        diameter = float(diameter)
        if not (math.isfinite(diameter) and diameter > 0.0):
            raise InputError(
                "diameter", f"{show(diameter)} m is not allowed; it must be > 0 m", value=diameter
            )
        super().__init__(name, math.pi * diameter**2 / 4.0, diameter, aoa_max=math.pi)
        self.diameter = diameter
        self._breaks = np.asarray(breaks, dtype=float)
        self._coef = {
            k: np.asarray(c, dtype=float) for k, c in (("cl", cl_coef), ("cd", cd_coef), ("cm", cm_coef))
        }
        self.spin_damping = float(spin_damping)
        self.disc_damping = tuple(float(v) for v in disc_damping)
        self.source = source

    # -- makers -----------------------------------------------------------------------
    @classmethod
    def hummel(
        cls, diameter: float = ULTRASTAR_DIAMETER, coefficients: dict | None = None, *, rate_terms=False
    ) -> DiscAero:
        """Hummel's linear model with FrisPy's coefficients (:data:`HUMMEL`), exact (one piece each).

        ``rate_terms`` adds the damping of the axis' roll and pitch rates and the roll from the
        spin (``PTxwx``, ``PTywy``, ``PTxwz``).  They are off by default: FrisPy multiplies them by
        rates in rad/s, and with them the default throw of docs/discs.md (14 m/s, 10 Hz) climbs
        and stalls, 9.9 m in 3.1 s, against 17.6 m in 2.0 s without; no measured throw here
        decides between the two (docs/discs.md).
        """
        c = {**HUMMEL, **(coefficients or {})}
        if not rate_terms:
            c = {**c, "PTxwx": 0.0, "PTywy": 0.0, "PTxwz": 0.0}
        offset = 0.5 * math.pi  # alpha = theta - pi/2 on the one piece [0, pi] (dx = theta)
        a0 = math.radians(c["alpha_0_deg"])
        cl = [c["PLa"], c["PL0"] - c["PLa"] * offset]
        centre = offset + a0
        cd = [c["PDa"], -2.0 * c["PDa"] * centre, c["PD0"] + c["PDa"] * centre**2]
        cm = [c["PTya"], c["PTy0"] - c["PTya"] * offset]
        breaks = np.array([0.0, math.pi])
        return cls(
            "hummel-2003",
            breaks,
            np.array(cl)[:, None],
            np.array(cd)[:, None],
            np.array(cm)[:, None],
            diameter,
            spin_damping=-c["PTzwz"] * float(diameter),
            disc_damping=(
                c["PTxwx"] * float(diameter),
                c["PTywy"] * float(diameter),
                c["PTxwz"] * float(diameter),
            ),
            source="Hummel (2003), linear model, FrisPy 2.0.2's coefficients",
        )

    @classmethod
    def from_samples(
        cls,
        alpha_deg,
        cl,
        cd,
        cm,
        diameter: float,
        *,
        name: str = "disc table",
        interpolation: str = "linear",
        spin_damping: float = 0.0,
        source: str = "",
        extrapolate: str = "error",
    ) -> DiscAero:
        """A disc model from samples of ``CL``, ``CD``, ``CM`` against ``alpha`` (deg, -90 to 90).

        ``extrapolate="clamp"`` continues a table that stops short of -90 or 90 deg with its end
        values; by default such a table is an error.
        """
        alpha = _column("alpha_deg", alpha_deg)
        steps = np.diff(alpha)
        if np.any(steps <= 0):
            i = int(np.argmax(steps <= 0))
            raise InputError(
                "alpha_deg",
                f"angles {alpha[i]:g} and {alpha[i + 1]:g} deg (values {i + 1}, {i + 2}) do not "
                "increase; sorted angles are required",
                value=float(alpha[i + 1]),
            )
        values = {k: _column(k, v, alpha.size) for k, v in (("cl", cl), ("cd", cd), ("cm", cm))}
        if interpolation not in INTERPOLATIONS:
            raise InputError("interpolation", f"{interpolation!r} is not one of {', '.join(INTERPOLATIONS)}")
        if alpha[0] < -90.0 - 1e-9 or alpha[-1] > 90.0 + 1e-9:
            raise InputError(
                "alpha_deg",
                f"the table spans {alpha[0]:g} to {alpha[-1]:g} deg, beyond -90 to 90 deg",
                value=float(alpha[0] if alpha[0] < -90 else alpha[-1]),
                allowed="[-90, 90] deg",
            )
        if alpha[0] > -90.0 + 1e-9 or alpha[-1] < 90.0 - 1e-9:
            if extrapolate != "clamp":
                raise InputError(
                    "alpha_deg",
                    f"the table covers {alpha[0]:g} to {alpha[-1]:g} deg, but a disc may meet the "
                    "air at any angle from -90 to 90 deg; extend the table, or pass extrapolate='clamp' "
                    "(--extrapolate clamp on the command line: its end values beyond)",
                    value=float(alpha[0]),
                    allowed="-90 to 90 deg",
                )
            if alpha[0] > -90.0:
                alpha = np.concatenate([[-90.0], alpha])
                values = {k: np.concatenate([[v[0]], v]) for k, v in values.items()}
            if alpha[-1] < 90.0:
                alpha = np.concatenate([alpha, [90.0]])
                values = {k: np.concatenate([v, [v[-1]]]) for k, v in values.items()}
        theta = np.radians(alpha) + 0.5 * math.pi
        theta[0], theta[-1] = 0.0, math.pi  # the ends exactly (radians of -90 + pi/2 is ~1e-16)
        coef = {k: _pieces(theta, v, interpolation) for k, v in values.items()}
        return cls(
            name,
            theta,
            coef["cl"],
            coef["cd"],
            coef["cm"],
            diameter,
            spin_damping=spin_damping,
            source=source,
        )

    @classmethod
    def from_shotshaper(cls, path, extrapolate: str = "error") -> DiscAero:
        """The tables of a shotshaper disc file (YAML), as shotshaper's ``DiscGolfDisc`` reads them.

        ``extrapolate="clamp"`` takes a file whose angles stop short of -90 or 90 deg (its end
        values beyond); by default such a file is an error (:meth:`from_samples`).
        """
        data = read_shotshaper(path)
        return cls.from_samples(
            data["alpha"],
            data["Cl"],
            data["Cd"],
            data["Cm"],
            data["diameter"],
            name=f"shotshaper:{Path(path).stem}",
            source=f"shotshaper disc file {Path(path).name}, interpolated linearly as shotshaper does",
            extrapolate=extrapolate,
        )

    @classmethod
    def from_csv(cls, path, extrapolate: str = "error") -> DiscAero:
        """The tables of ringwing's own disc table (:mod:`ringwing.aero.disc_table`), as the file says.

        Interpolated linearly, or by PCHIP where the file's ``interpolation`` says so;
        ``extrapolate="clamp"`` takes a file whose angles stop short of -90 or 90 deg.
        """
        from .disc_table import read_disc_table

        data = read_disc_table(path)
        header = data["header"]
        return cls.from_samples(
            data["alpha_deg"],
            data["cl"],
            data["cd"],
            data["cm"],
            header["diameter_m"],
            name=header["name"],
            interpolation=header.get("interpolation", "linear"),
            source=f"disc table {Path(path).name}: {header['provenance']}",
            extrapolate=extrapolate,
        )

    # -- the model ----------------------------------------------------------------------
    def coefficients(self, alpha_deg) -> dict[str, np.ndarray]:
        """``CL``, ``CD``, ``CM`` at the disc's angles of attack ``alpha_deg`` (deg, -90 to 90)."""
        alpha = np.asarray(alpha_deg, dtype=float)
        if np.any(~np.isfinite(alpha)) or np.any(np.abs(alpha) > 90.0 + 1e-9):
            raise InputError(
                "alpha_deg", f"{show(alpha_deg)} is outside -90 to 90 deg", allowed="[-90, 90] deg"
            )
        theta = np.clip(np.radians(alpha) + 0.5 * math.pi, 0.0, math.pi)
        return {k: self._evaluate(k, theta) for k in ("cl", "cd", "cm")}

    def _evaluate(self, key, theta):
        from scipy.interpolate import PPoly

        coef = self._coef[key]
        return PPoly(np.concatenate([np.zeros((4 - coef.shape[0], coef.shape[1])), coef]), self._breaks)(
            theta
        )

    def _cl(self, aoa):
        return self._evaluate("cl", aoa)

    def _cd(self, aoa):
        return self._evaluate("cd", aoa)

    def _cop_m(self, aoa):
        return np.zeros_like(np.asarray(aoa, dtype=float))  # at the centre: the moment says where

    def _pieces(self):
        m = self._breaks.size - 1
        return self._breaks, self._coef["cl"], self._coef["cd"], np.zeros((1, m))

    @property
    def shear_coef(self) -> float:
        """The faces' laminar wall shear (Blasius on the diameter); 0 when the model damps the spin."""
        return 0.0 if self.spin_damping > 0.0 else super().shear_coef

    def _build_kernel(self):
        from ringwing.core.aerokernel import make_kernel

        breaks, cl_coef, cd_coef, cop_coef = self._pieces()
        return make_kernel(
            breaks,
            cl_coef,
            cd_coef,
            cop_coef,
            reference_area=self.reference_area,
            shear_coef=self.shear_coef,
            aoa_max=math.pi,
            spin_poly=self.spin_poly,
            cm_coef=self._coef["cm"] * self.diameter,
        )


def _pieces(theta: np.ndarray, values: np.ndarray, interpolation: str) -> np.ndarray:
    """Piecewise polynomial coefficients (PPoly form, highest power first) through the samples."""
    if interpolation == "linear":
        return np.stack([np.diff(values) / np.diff(theta), values[:-1]])
    from scipy.interpolate import PchipInterpolator

    return PchipInterpolator(theta, values).c


def read_shotshaper(path) -> dict:
    """A shotshaper disc file: ``diameter``, ``J_xy``, ``J_z`` (per unit mass), ``alpha``, ``Cl``...

    Read with a YAML parser, as shotshaper reads it (``yaml.load``); a missing key, or a file
    that is not YAML, is a ValueError naming the file.
    """
    import yaml

    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(
            "path", f"{str(path)!r} does not exist; give a shotshaper disc file (.yaml)"
        ) from None
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise InputError("path", f"{path.name}: not a YAML disc file ({type(exc).__name__})") from None
    keys = ("diameter", "J_xy", "J_z", "alpha", "Cl", "Cd", "Cm")
    if not isinstance(data, dict):
        raise InputError("path", f"{path.name}: not a shotshaper disc file (no keys {', '.join(keys)})")
    missing = [k for k in keys if k not in data]
    if missing:
        raise InputError(
            "path",
            f"{path.name}: the key(s) {', '.join(missing)} are missing (shotshaper's: {', '.join(keys)})",
        )
    return data


__all__ = ["HUMMEL", "INTERPOLATIONS", "ULTRASTAR_DIAMETER", "DiscAero", "read_shotshaper"]
