"""Lift, drag and centre of pressure against the angle of attack, as the paper's fig:results.

The tables (the paper's CFD, here its reconstruction) are drawn with the
range of their family of admissible tables where they have one
(:class:`ringwing.aero.family.TableFamily`), beside the analytic theories
of Ribner/Pivko, Weissinger and Tarr, and Hirata et al.'s single published
point at 2 deg as the paper reports it (relative to each CFD model,
:func:`ringwing.aero.hirata_implied`).  Coefficients are evaluated from the
models passed in; nothing is flown.
"""

from __future__ import annotations

import numpy as np

from .labels import model_name

#: Largest angle of attack at which the small-angle theories are drawn, deg
#: (the library warns above 10 deg; 15 deg shows where they part from the tables).
THEORY_MAX_DEG = 15.0
#: CFD inflow speed of the paper's tables, m/s (Tarr's viscous drag is drawn at it).
CFD_SPEED = 17.35
#: Line styles of the theories (after the tables' colours) and of the centre-of-mass lines.
THEORY_STYLES = ("--", "-.", (0, (5, 1.5, 1, 1.5, 1, 1.5)), ":")
COM_STYLES = ("--", ":", "-.")


def _models(models) -> list[tuple[str, object]]:
    if models is None:
        return []
    if isinstance(models, dict):
        return list(models.items())
    if hasattr(models, "cl") and hasattr(models, "cd"):
        return [(model_name(models), models)]
    return [(model_name(m), m) for m in models]


def _family_range(model, aoa):
    """Lowest and highest CL, CD and COP fraction over the family's extreme members, or None."""
    family = getattr(model, "family", None)
    if family is None:
        return None
    members = [family.table(shape) for shape in family.extreme_members()[1:]]
    curves = np.array([_curves(member, aoa) for member in members])  # (member, quantity, angle)
    return curves.min(axis=0), curves.max(axis=0)


def _curves(model, aoa, speed=None):
    return np.array([
        model.cl(aoa),
        model.cd(aoa, speed=speed),
        model.cop(aoa) / model.reference_length,
    ])  # fmt: skip


def plot_aero_coefficients(
    tables,
    theories=None,
    path=None,
    *,
    hirata: bool = True,
    band: bool = True,
    com=None,
    aoa_max_deg: float = 45.0,
    theory_max_deg: float = THEORY_MAX_DEG,
    speed: float = CFD_SPEED,
):
    """CL, CD and the centre of pressure against the angle of attack (fig:results).

    Parameters
    ----------
    tables : AeroModel, list or dict label -> AeroModel
        The tables (``ringwing.aero.get_model("k-omega-sst")`` ...), solid lines.
    theories : AeroModel, list or dict label -> AeroModel, optional
        Analytic models (``get_model("weissinger", ring)`` ...), broken lines
        up to ``theory_max_deg``.  Their drag is what they give: Tarr's with
        its viscous term at ``speed``, Ribner/Pivko's and Weissinger's the
        induced drag alone (plus their ``cd0``).  They give no centre of
        pressure and are not drawn on that panel.
    path : str or Path, optional
        Where to save the figure (format from the suffix).
    hirata : bool
        Mark Hirata et al.'s point at 2 deg as implied by each table of the
        paper's two turbulence models.
    band : bool
        Shade each table's family range: the lowest and highest value over
        the family's extreme members (each shape parameter at its low and
        high end, the others nominal).
    com : dict, optional
        ``{label: metres behind the leading edge}``: the centre of mass of
        rings, as horizontal lines on the COP panel (where they cross it the
        torque flips).
    aoa_max_deg, theory_max_deg : float
        Largest angle of attack drawn for the tables and the theories, deg.
    speed : float
        Airspeed of Tarr's viscous drag, m/s (default the CFD's).

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .figures import pyplot, save_figure
    from .panels import figure_legend

    tables, theories = _models(tables), _models(theories)
    if not tables and not theories:
        raise ValueError("tables: give at least one aerodynamic model")
    for name, value in (("aoa_max_deg", aoa_max_deg), ("theory_max_deg", theory_max_deg)):
        if not (isinstance(value, (int, float)) and 0 < value <= 90):
            raise ValueError(f"{name}: {value!r} is not allowed; give an angle in (0, 90] deg")
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14.0, 5.2), layout="constrained")
    aoa_deg = np.linspace(0.0, aoa_max_deg, 361)
    aoa = np.radians(aoa_deg)
    for i, (label, model) in enumerate(tables):
        colour = f"C{i}"
        values = _curves(model, aoa)
        spread = _family_range(model, aoa) if band else None
        for k, ax in enumerate(axes):
            if spread is not None:
                ax.fill_between(
                    aoa_deg,
                    spread[0][k],
                    spread[1][k],
                    color=colour,
                    alpha=0.2,
                    linewidth=0,
                    label=f"{label}, family range",
                    gid="family-range",
                )
            ax.plot(aoa_deg, values[k], color=colour, linewidth=1.8, label=label, gid="table")
        if hirata:
            point = _hirata(model)
            if point is not None:
                for ax, key in zip(axes[:2], ("cl", "cd"), strict=True):
                    ax.plot(
                        point["aoa_deg"],
                        point[key],
                        "D",
                        color=colour,
                        markeredgecolor="k",
                        markersize=6,
                        label=f"Hirata et al., implied by {label}",
                        gid="hirata",
                    )
    theory_deg = aoa_deg[aoa_deg <= theory_max_deg]
    for i, (label, model) in enumerate(theories):
        values = _curves(model, np.radians(theory_deg), speed=speed)
        for k, ax in enumerate(axes[:2]):
            ax.plot(
                theory_deg,
                values[k],
                color=f"C{(len(tables) + i) % 10}",
                linestyle=THEORY_STYLES[i % len(THEORY_STYLES)],
                linewidth=1.3,
                label=label,
                gid="theory",
            )
    reference = next((model.reference_length for _, model in tables), None)
    for j, (label, metres) in enumerate((com or {}).items()):
        if reference is None:
            break
        axes[2].axhline(
            metres / reference,
            color="k",
            linewidth=1.0,
            linestyle=COM_STYLES[j % len(COM_STYLES)],
            label=label,
            gid="com",
        )
    axes[0].set_ylabel(r"lift coefficient $C_L$")
    axes[1].set_ylabel(r"drag coefficient $C_D$")
    axes[2].set_ylabel(r"centre of pressure $x_\mathrm{COP}/l$ behind the leading edge")
    for ax in axes:
        ax.set_xlabel(r"angle of attack $\alpha$ [°]")
        ax.set_xlim(0.0, aoa_max_deg)
        ax.grid(True, alpha=0.3)
    figure_legend(fig, axes)
    axes[0].set_ylim(bottom=0.0)
    axes[1].set_ylim(bottom=0.0)
    if path is not None:
        save_figure(fig, path)
    return fig


def _hirata(model):
    from ..aero.analytic import hirata_implied

    try:
        return hirata_implied(model)
    except ValueError:
        return None  # not one of the paper's turbulence models: the paper compares Hirata with those only


__all__ = ["CFD_SPEED", "THEORY_MAX_DEG", "plot_aero_coefficients"]
