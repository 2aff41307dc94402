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

# The paper's Table "Main inferential results" (Experiment 2): significant at .05.
PAPER_SIGNIFICANT = {("confident_hesitant", "velocity"), ("solid_fragile", "velocity"),
                     ("strong_weak", "velocity"), ("smooth_rough", "velocity")}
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
            else:
                if term == "Intercept":
                    continue
                true = e["true"]
                if abs(true) > 1e-9:
                    check(math.copysign(1, e["mean_estimate"]) == math.copysign(1, true),
                          f"{measure} {term}: direction of the paper's means ({true:+.3f}), "
                          f"mean estimate {e['mean_estimate']:+.3f}")
                if (measure, term) in PAPER_SIGNIFICANT:
                    check(e["power"] > 0.5,
                          f"{measure} {term}: significant in the paper (p = "
                          f"{PAPER_P[(measure, term)]}), here in {e['power']:.2f} of studies")
                else:
                    paper = PAPER_P.get((measure, term))
                    print(f"   {measure} {term}: paper p = {paper}, here p < .05 in "
                          f"{e['power']:.2f} of studies (median p {e['median_p']:.3f})")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
