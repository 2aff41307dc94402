#!/usr/bin/env python3
"""Experiment 2 statistics for `hri study analyse` and `hri study simulate --studies`.

Per measure a linear mixed model (statsmodels MixedLM, REML):
    value ~ velocity + distance + velocity:distance + (1 | participant)
with velocity = +0.5 acceleration / -0.5 deceleration and distance = +0.5 far / -0.5 near, so
`velocity` and `distance` are main effects (averaged over the other factor) and
`velocity:distance` is the difference of differences. p-values: Wald z, as statsmodels reports.

  analyse --csv DATA --out DIR           analysis.json, descriptives.md, means.png
  power --csv STUDIES --truth T --out DIR  power.json, power.md (coverage, power, p uniformity)
Exit codes: 0 ok, 2 bad input (a message names what was wrong).
"""
import argparse
import json
import math
import os
import sys
import warnings

CONDITIONS = {  # code: (velocity, distance, label) -- host/study/study_design.hpp
    "DN": (0, 0, "Deceleration + near"),
    "DF": (0, 1, "Deceleration + far"),
    "AN": (1, 0, "Acceleration + near"),
    "AF": (1, 1, "Acceleration + far"),
}
TERMS = ["Intercept", "velocity", "distance", "velocity:distance"]


def bad_input(message):
    print(f"study_analysis: error: {message}", file=sys.stderr)
    sys.exit(2)


def load(path, with_study=False):
    import pandas as pd

    try:
        df = pd.read_csv(path, dtype={"participant": str, "condition": str, "measure": str})
    except (OSError, ValueError) as e:
        bad_input(f"{path}: {e}")
    need = ["participant", "condition", "measure", "value"] + (["study"] if with_study else [])
    missing = [c for c in need if c not in df.columns]
    if missing:
        bad_input(f"{path}: missing column(s) {', '.join(missing)}")
    unknown = sorted(set(df["condition"]) - set(CONDITIONS))
    if unknown:
        bad_input(f"{path}: unknown condition(s) {', '.join(unknown)}")
    df["value"] = pd.to_numeric(df["value"], errors="coerce")
    if df["value"].isna().any() or not df["value"].map(math.isfinite).all():
        bad_input(f"{path}: non-numeric or non-finite value(s)")
    df["velocity"] = df["condition"].map(lambda c: CONDITIONS[c][0] - 0.5)
    df["distance"] = df["condition"].map(lambda c: CONDITIONS[c][1] - 0.5)
    return df


def fit(df):
    """One measure's mixed model; dict TERM -> estimate/se/p/ci plus variance components."""
    import numpy as np
    import statsmodels.formula.api as smf
    from statsmodels.tools.sm_exceptions import ConvergenceWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)
        warnings.simplefilter("ignore", RuntimeWarning)
        warnings.simplefilter("ignore", UserWarning)
        model = smf.mixedlm("value ~ velocity * distance", df, groups=df["participant"])
        try:
            result = model.fit(reml=True)
        except (np.linalg.LinAlgError, ValueError):
            # The gradient step can hit a singular matrix when the participant variance is
            # near zero; Powell's method needs no gradient.
            result = model.fit(reml=True, method="powell")
    ci = result.conf_int(alpha=0.05)
    effects = {}
    for term in TERMS:
        effects[term] = {
            "estimate": float(result.fe_params[term]),
            "se": float(result.bse_fe[term]),
            "p": float(result.pvalues[term]),
            "ci95": [float(ci.loc[term, 0]), float(ci.loc[term, 1])],
        }
    return {
        "fixed_effects": effects,
        "participant_var": float(result.cov_re.iloc[0, 0]),
        "residual_var": float(result.scale),
        "n_obs": int(len(df)),
        "n_participants": int(df["participant"].nunique()),
        "converged": bool(result.converged),
    }


def descriptives(df):
    out = {}
    for code, (_, _, label) in CONDITIONS.items():
        v = df.loc[df["condition"] == code, "value"]
        out[code] = {
            "label": label,
            "n": int(v.size),
            "mean": float(v.mean()) if v.size else None,
            "sd": float(v.std(ddof=1)) if v.size > 1 else None,
        }
    return out


def fmt_p(p):
    return "<.001" if p < 0.001 else f"{p:.3f}".lstrip("0")


def analyse(args):
    df = load(args.csv)
    os.makedirs(args.out, exist_ok=True)
    result = {"model": "value ~ velocity * distance + (1 | participant), REML, "
                       "velocity +-0.5 (acceleration +), distance +-0.5 (far +); statsmodels "
                       "MixedLM, Wald z p-values",
              "measures": {}}
    for measure, d in df.groupby("measure", sort=False):
        entry = {"descriptives": descriptives(d)}
        if d["participant"].nunique() >= 2 and d["condition"].nunique() == 4:
            entry.update(fit(d))
        else:
            entry["error"] = "needs >= 2 participants and all four conditions"
        result["measures"][measure] = entry
    with open(os.path.join(args.out, "analysis.json"), "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    lines = ["| measure | " + " | ".join(c for c in CONDITIONS) +
             " | velocity p | distance p | interaction p |",
             "| --- |" + " --- |" * 7]
    for measure, entry in result["measures"].items():
        cells = []
        for code in CONDITIONS:
            s = entry["descriptives"][code]
            cells.append("-" if s["mean"] is None else
                         f"{s['mean']:.2f} ({s['sd']:.2f})" if s["sd"] is not None else
                         f"{s['mean']:.2f}")
        ps = ["-"] * 3
        if "fixed_effects" in entry:
            fe = entry["fixed_effects"]
            ps = [fmt_p(fe[t]["p"]) for t in TERMS[1:]]
        lines.append(f"| {measure} | " + " | ".join(cells) + " | " + " | ".join(ps) + " |")
    with open(os.path.join(args.out, "descriptives.md"), "w") as f:
        f.write("Mean (SD) per condition (DN deceleration+near, DF deceleration+far, "
                "AN acceleration+near, AF acceleration+far) and mixed-model p-values.\n\n")
        f.write("\n".join(lines) + "\n")
    plot_means(result, os.path.join(args.out, "means.png"))
    print("\n".join(lines))
    print(f"wrote {os.path.join(args.out, 'analysis.json')}, descriptives.md, means.png")


def plot_means(result, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    measures = [m for m, e in result["measures"].items() if "fixed_effects" in e]
    if not measures:
        return
    cols = 4
    rows = (len(measures) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.6 * rows), squeeze=False)
    for ax, m in zip(axes.flat, measures):
        d = result["measures"][m]["descriptives"]
        for dist, (codes, style) in enumerate([(("DN", "AN"), "o-"), (("DF", "AF"), "s--")]):
            means = [d[c]["mean"] for c in codes]
            errs = [1.96 * d[c]["sd"] / math.sqrt(d[c]["n"]) if d[c]["sd"] else 0 for c in codes]
            ax.errorbar([0, 1], means, yerr=errs, fmt=style, capsize=3,
                        label="near" if dist == 0 else "far")
        p = result["measures"][m]["fixed_effects"]["velocity"]["p"]
        ax.set_title(f"{m}\nvelocity p {fmt_p(p)}", fontsize=8)
        ax.set_xticks([0, 1], ["decel.", "accel."])
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(measures):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def power(args):
    from scipy import stats

    df = load(args.csv, with_study=True)
    try:
        with open(args.truth) as f:
            truth = json.load(f)
    except (OSError, ValueError) as e:
        bad_input(f"{args.truth}: {e}")
    alpha = args.alpha
    fits = {}  # measure -> term -> list of (estimate, lo, hi, p)
    failed = {}
    for (study, measure), d in df.groupby(["study", "measure"], sort=True):
        try:
            r = fit(d)
        except Exception as e:  # a singular study is counted, not fatal
            failed[measure] = failed.get(measure, 0) + 1
            print(f"study {study} {measure}: fit failed: {e}", file=sys.stderr)
            continue
        for term in TERMS:
            fe = r["fixed_effects"][term]
            fits.setdefault(measure, {}).setdefault(term, []).append(
                (fe["estimate"], fe["ci95"][0], fe["ci95"][1], fe["p"]))
    out = {"studies": truth.get("studies"), "participants": truth.get("participants"),
           "alpha": alpha, "measures": {}}
    lines = ["| measure | term | true | mean estimate | 95 % CI covers true | power (p < "
             f"{alpha}) | median p |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for measure, terms in fits.items():
        true = truth["measures"].get(measure, {})
        entry = {"fits_failed": failed.get(measure, 0)}
        for term, rows in terms.items():
            t = true.get(term)
            est = [r[0] for r in rows]
            ps = sorted(r[3] for r in rows)
            e = {"true": t, "fits": len(rows), "mean_estimate": sum(est) / len(est),
                 "power": sum(p < alpha for p in ps) / len(ps),
                 "median_p": ps[len(ps) // 2]}
            if t is not None:
                e["coverage"] = sum(r[1] <= t <= r[2] for r in rows) / len(rows)
                if t == 0:  # null effect: p should be uniform on [0, 1]
                    e["ks_uniform_p"] = float(stats.kstest(ps, "uniform").pvalue)
            entry[term] = e
            cov = f"{e['coverage']:.3f}" if "coverage" in e else "-"
            lines.append(f"| {measure} | {term} | {t if t is None else round(t, 4)} | "
                         f"{e['mean_estimate']:.4f} | {cov} | {e['power']:.3f} | "
                         f"{fmt_p(e['median_p'])} |")
        out["measures"][measure] = entry
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "power.json"), "w") as f:
        json.dump(out, f, indent=2)
        f.write("\n")
    with open(os.path.join(args.out, "power.md"), "w") as f:
        f.write(f"{truth.get('studies')} simulated studies of {truth.get('participants')} "
                f"participants (effects {truth.get('effects_file')}, seed {truth.get('seed')}).\n\n")
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote {os.path.join(args.out, 'power.json')}, power.md")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    a = sub.add_parser("analyse")
    a.add_argument("--csv", required=True)
    a.add_argument("--out", required=True)
    p = sub.add_parser("power")
    p.add_argument("--csv", required=True)
    p.add_argument("--truth", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--alpha", type=float, default=0.05)
    args = parser.parse_args()
    try:
        import statsmodels  # noqa: F401
    except ImportError:
        bad_input("needs statsmodels (Debian: python3-statsmodels; ./dev.sh deps)")
    analyse(args) if args.command == "analyse" else power(args)


if __name__ == "__main__":
    main()
