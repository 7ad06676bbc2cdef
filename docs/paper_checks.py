"""Print the table of docs/aero.md: the paper's statements about its simulation, for tables v1 and v2.

Run ``python docs/paper_checks.py``; it flies launch 1 and L1-L4 with each
shipped table (ringwing.experiment.paper_checks).  These are the paper's words
about its CFD-based simulation, not the measured flights.
"""

from ringwing.experiment.paper_checks import ANGLE_SERIES, trajectory_checks

MODELS = ("k-omega-sst@1", "k-omega-sst@2", "transition-sst@1", "transition-sst@2")
ROWS = (
    ("first drop absorbed (launch 1)", "about 0.3 s", "first_drop_end_s", "{:.2f} s"),
    ("second drop starts (launch 1)", "about 2.8 s", "second_drop_start_s", "{:.2f} s"),
    ("AoA run-away sets in (launch 1)", "after about 10 deg", "runaway_aoa_deg", "{:.1f} deg"),
    ("torque flip (launch 1)", "near 6.5 deg", "flip_aoa_deg", "{:.2f} deg"),
    ("equilibrium phase (launch 1)", "'predicted well'", "equilibrium_s", "{:.2f} s"),
    (
        "second drop to landing (launch 1)",
        "'predicted well' (observed about 1.5 s)",
        "second_drop_s",
        "{:.2f} s",
    ),
    ("time aloft (launch 1)", "longer than measured 4.33 s", "time_aloft_s", "{:.2f} s"),
)


def main() -> None:
    checks = {m: trajectory_checks(m) for m in MODELS}
    print("| statement of the paper | paper | " + " | ".join(MODELS) + " |")
    print("|---|---|" + "---|" * len(MODELS))
    for label, paper, key, fmt in ROWS:
        print(f"| {label} | {paper} | " + " | ".join(fmt.format(checks[m][key]) for m in MODELS) + " |")
    for name in ANGLE_SERIES:
        cells = " | ".join(f"{checks[m]['farther_m'][name]:+.2f} m" for m in MODELS)
        print(f"| {name}: simulated minus measured distance | farther (> 0) | {cells} |")


if __name__ == "__main__":
    main()
