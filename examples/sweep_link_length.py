#!/usr/bin/env python3
"""Sweep the femur length of a design and plot the robot's total mass against the worst
utilisation of all its checks (`import blue`; matplotlib draws the figure).

    PYTHONPATH=build python3 examples/sweep_link_length.py --out sweep.png
    PYTHONPATH=build python3 examples/sweep_link_length.py --femur 180mm 200mm 220mm

Each value is set with `set={"robot.dimensions.femur": ...}` as `blue check --set` does, so
everything written from the femur's length (the DH chain, the parts' poses, the femur's stress
lever) moves with it; blue.check then runs every check. The worst utilisation is the largest
finite value/limit ratio (1 is at the limit, above 1 fails). Writes the figure (PNG) and a
CSV of the numbers beside it, and prints one line per design.
"""
import argparse
import csv
import math
import pathlib
import sys

import blue


def worst_check(run):
    """(utilisation, check id) of the check nearest to or furthest past its limit."""
    rated = [(c["utilisation"], c["id"]) for c in run.checks
             if c["utilisation"] is not None and math.isfinite(c["utilisation"])]
    return max(rated) if rated else (0.0, "")


def sweep(femurs, design=None):
    """One row per femur length: femur [m], total mass [kg], worst utilisation, its check, verdict."""
    rows = []
    for femur in femurs:
        d = blue.load_design(design, set={"robot.dimensions.femur": femur})
        run = blue.check(d)
        utilisation, check_id = worst_check(run)
        rows.append({"femur_m": d.dimensions["femur"], "total_mass_kg": run.total_mass_kg,
                     "worst_utilisation": utilisation, "worst_check": check_id, "verdict": run.verdict})
        print(f"femur {d.dimensions['femur'] * 1e3:6.1f} mm: total mass {run.total_mass_kg:.3f} kg, "
              f"worst utilisation {utilisation:.3f} ({check_id}), verdict {run.verdict}", flush=True)
    return rows


def plot(rows, out):
    import matplotlib
    matplotlib.use("Agg")  # files only, no display needed
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    x = [r["worst_utilisation"] for r in rows]
    y = [r["total_mass_kg"] for r in rows]
    ax.plot(x, y, "o-", color="tab:blue")
    for r in rows:
        ax.annotate(f"{r['femur_m'] * 1e3:.0f} mm", (r["worst_utilisation"], r["total_mass_kg"]),
                    textcoords="offset points", xytext=(5, 5), fontsize=8)
    ax.axvline(1.0, color="tab:red", linestyle="--", linewidth=1, label="limit (utilisation 1)")
    ax.set_xlabel("worst utilisation of all checks [-]")
    ax.set_ylabel("total mass [kg]")
    ax.set_title("Femur length sweep: mass against the worst check")
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("design", nargs="?", default=None, help="design file (default: the embedded BLUE design)")
    p.add_argument("--femur", nargs="+", default=["160mm", "180mm", "200mm", "220mm", "240mm"],
                   help="femur lengths with units (default: 160mm to 240mm in 20 mm steps)")
    p.add_argument("--out", default="sweep_link_length.png", help="figure to write (PNG); the CSV goes beside it")
    args = p.parse_args(argv)
    rows = sweep(args.femur, args.design)
    out = pathlib.Path(args.out)
    plot(rows, out)
    with open(out.with_suffix(".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {out} and {out.with_suffix('.csv')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
