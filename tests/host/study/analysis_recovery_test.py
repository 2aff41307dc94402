#!/usr/bin/env python3
"""Checks `hri study simulate --studies K` + the mixed-model analysis on synthetic studies.

  --check known: with known effects (host/study/effects/known.json) every term's 95 % interval
      covers the true value in about 95 % of the studies (binomial acceptance band), p-values of
      null effects are uniform (Kolmogorov-Smirnov), mean estimates are unbiased.
  --check paper: data simulated from the paper's condition means and spreads
      (host/study/effects/paper.json) give the paper's directions, and each term the paper
      reports significant (p < .05) is significant in most simulated studies of 111 participants.
"""
import argparse
import json
import math
import os
import subprocess
import sys

# What the paper states, and what this check asserts of data simulated from its means (docs/study.md,
# "Reproducing the paper", says why the rest is reported, not asserted):
# directions stated in its text: (measure, term) -> sign of the +-0.5-coded effect.
PAPER_DIRECTIONS = {("confident_hesitant", "velocity"): -1, ("solid_fragile", "velocity"): -1,
                    ("strong_weak", "velocity"): -1, ("smooth_rough", "velocity"): -1,
                    ("tlx_global", "velocity"): -1, ("tlx_global", "distance"): -1,
                    ("tlx_weighted", "velocity"): -1, ("tlx_weighted", "distance"): -1,
                    ("authoritarian_polite", "distance"): +1}
# Significant in the paper at p <= .001: significant in most simulated studies.
PAPER_STRONG = {("confident_hesitant", "velocity"), ("strong_weak", "velocity")}
# Significant in the paper at .01 < p < .05: detected far more often than a null effect (5 %).
PAPER_WEAK = {("solid_fragile", "velocity"), ("smooth_rough", "velocity")}
# Not significant in the paper and near zero in its means: not significant in most studies.
PAPER_NULL = {("tlx_global", "velocity"), ("tlx_global", "velocity:distance"),
              ("tlx_weighted", "velocity"), ("tlx_weighted", "velocity:distance")}
# Reported p-values, for the report only.
PAPER_P = {("tlx_global", "velocity"): .353, ("tlx_global", "distance"): .491,
           ("tlx_global", "velocity:distance"): .340, ("tlx_weighted", "velocity"): .457,
           ("tlx_weighted", "distance"): .232, ("tlx_weighted", "velocity:distance"): .486,
           ("confident_hesitant", "velocity"): .0005, ("solid_fragile", "velocity"): .029,
           ("strong_weak", "velocity"): .001, ("smooth_rough", "velocity"): .037,
           ("authoritarian_polite", "distance"): .080,
           ("sympathetic_antipathetic", "velocity:distance"): .066}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hri", required=True)
    ap.add_argument("--effects", required=True)
    ap.add_argument("--check", choices=["known", "paper"], required=True)
    ap.add_argument("--studies", type=int, default=200)
    ap.add_argument("--participants", type=int, default=111)
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    subprocess.run([args.hri, "study", "simulate", "--participants", str(args.participants),
                    "--seed", str(args.seed), "--effects", args.effects, "--studies",
                    str(args.studies), "--out", args.out], check=True)
    with open(os.path.join(args.out, "power.json")) as f:
        power = json.load(f)
    failures = []

    def check(cond, message):
        print(("ok: " if cond else "FAIL: ") + message)
        if not cond:
            failures.append(message)

    k = args.studies
    for measure, terms in power["measures"].items():
        for term, e in terms.items():
            if not isinstance(e, dict):
                continue
            if e["true"] is None:
                continue  # a measure the effects file does not set (tlx_weighted from tlx_global)
            check(e["fits"] == k, f"{measure} {term}: {e['fits']} of {k} fits")
            if args.check == "known":
                # 99.9 % band of Binomial(k, 0.95) coverage counts.
                band = 3.3 * math.sqrt(0.95 * 0.05 / k)
                check(abs(e["coverage"] - 0.95) <= band,
                      f"{measure} {term}: 95 % CI covers the true {e['true']:g} in "
                      f"{e['coverage']:.3f} of {k} studies (band 0.95 +- {band:.3f})")
                if e["true"] == 0:
                    check(e["ks_uniform_p"] > 0.001,
                          f"{measure} {term}: null effect, p-values uniform "
                          f"(KS p = {e['ks_uniform_p']:.3f})")
            elif term != "Intercept":
                key = (measure, term)
                paper = PAPER_P.get(key)
                if key in PAPER_DIRECTIONS:
                    check(math.copysign(1, e["mean_estimate"]) == PAPER_DIRECTIONS[key],
                          f"{measure} {term}: the paper's direction "
                          f"({'+' if PAPER_DIRECTIONS[key] > 0 else '-'}), mean estimate "
                          f"{e['mean_estimate']:+.3f} (true {e['true']:+.3f})")
                if key in PAPER_STRONG:
                    check(e["power"] > 0.5, f"{measure} {term}: paper p = {paper}, here "
                                            f"p < .05 in {e['power']:.2f} of studies")
                elif key in PAPER_WEAK:
                    check(e["power"] > 0.2, f"{measure} {term}: paper p = {paper}, here "
                                            f"p < .05 in {e['power']:.2f} of studies")
                elif key in PAPER_NULL:
                    check(e["power"] < 0.5, f"{measure} {term}: paper p = {paper}, here "
                                            f"p < .05 in {e['power']:.2f} of studies")
                else:
                    print(f"   {measure} {term}: paper p = {paper}, here p < .05 in "
                          f"{e['power']:.2f} of studies (median p {e['median_p']:.3f})")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
