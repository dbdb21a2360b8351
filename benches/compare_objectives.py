"""The objectives side by side on the gallery: ICR radius and p_force_closure (sigma = 1 % of the perimeter) reached by "paper", "epsilon" and "robust".

Run: .venv/bin/python benches/compare_objectives.py  (prints the table of benches/README.md)
"""

from __future__ import annotations

import time

import numpy as np

import fcgrasp
from fcgrasp import shapes

OBJECTIVES = ("paper", "epsilon", "robust")


def main(seeds: int = 3) -> None:
    print("| shape | " + " | ".join(f"{o} radius / P" for o in OBJECTIVES) + " | "
          + " | ".join(f"{o} p_fc" for o in OBJECTIVES) + " |")
    print("|---" * (1 + 2 * len(OBJECTIVES)) + "|")
    totals = {o: [[], []] for o in OBJECTIVES}
    started = time.perf_counter()
    for name in shapes.names():
        v = shapes.get(name)
        perimeter = fcgrasp.Polygon(v).perimeter
        radii, probabilities = {}, {}
        for objective in OBJECTIVES:
            r_list, p_list = [], []
            for seed in range(seeds):
                result = fcgrasp.solve(v, objective=objective, seed=seed)
                regions = fcgrasp.contact_regions(v, result.contacts, mu=result.mu)
                robust = fcgrasp.robust_quality(
                    v, result.contacts, mu=result.mu, position_sigma=0.01 * perimeter, samples=10_000, seed=seed
                )
                r_list.append(regions.radius / perimeter)
                p_list.append(robust.p_force_closure)
            radii[objective], probabilities[objective] = np.median(r_list), np.median(p_list)
            totals[objective][0].append(radii[objective])
            totals[objective][1].append(probabilities[objective])
        print(f"| {name} | " + " | ".join(f"{radii[o]:.4f}" for o in OBJECTIVES) + " | "
              + " | ".join(f"{probabilities[o]:.3f}" for o in OBJECTIVES) + " |")
    print("| **mean** | " + " | ".join(f"**{np.mean(totals[o][0]):.4f}**" for o in OBJECTIVES) + " | "
          + " | ".join(f"**{np.mean(totals[o][1]):.3f}**" for o in OBJECTIVES) + " |")
    print(f"\n({seeds} seeds per shape and objective, medians; {time.perf_counter() - started:.0f} s)")


if __name__ == "__main__":
    main()
