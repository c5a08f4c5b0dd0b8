#!/usr/bin/env python3
"""Table of quads_iso_vs_shear.sh's runs: per mesh, iso alone against iso+shear at the same h.

usage: summarize_quads.py OUT_DIR   (reads OUT_DIR/*.shear.json and *.iso.json)
"""
import glob
import json
import os
import sys


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def main():
    out = sys.argv[1]
    rows = []
    for sp in sorted(glob.glob(os.path.join(out, "*.shear.json"))):
        m = os.path.basename(sp)[:-len(".shear.json")]
        s = load(sp)
        i = load(os.path.join(out, m + ".iso.json"))
        rows.append((m, s, i))
    print("| mesh | cones | h | quads iso / shear | mean abs(angle - 90) iso / shear | within 10 deg | "
          "min scaled Jacobian | folded corners extracted -> relaxed, iso / shear | valences off cones |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    def q(d):
        return d["quads"] if d and d.get("quads") and d["quads"].get("ok") else None
    for m, s, i in rows:
        qs, qi = q(s), q(i)
        if qs is None:
            print("| %s | | | no quads (%s) | | | | | |" % (m, (s or {}).get("error", "no run")))
            continue
        cones = s["runs"][0]["cones"]
        def pair(f, fmt):
            a = fmt % f(qi) if qi else "-"
            return "%s / %s" % (a, fmt % f(qs))
        def quads_pair(qi, qs):
            if not qi:
                return "- / %d" % qs["quads"]
            a = "%d" % qi["quads"]
            if abs(qi["quad_size"] - qs["quad_size"]) > 1e-9 * qs["quad_size"]:
                a += " (h %.4g)" % qi["quad_size"]
            return "%s / %d" % (a, qs["quads"])
        def folds(x):
            r = x["relaxation"]
            return "%d -> %d" % (r["folded_corners_before"], r["folded_corners_after"])
        print("| %s | %d | %.4g | %s | %s | %s | %s | %s / %s | %s |" % (
            m, cones, qs["quad_size"], quads_pair(qi, qs),
            pair(lambda x: x["quality"]["mean_angle_deviation_deg"], "%.2f"),
            pair(lambda x: x["quality"]["fraction_within_10_deg"], "%.2f"),
            pair(lambda x: x["quality"]["min_scaled_jacobian"], "%.2f"),
            folds(qi) if qi else "-", folds(qs), qs.get("valences_off_cones", "")))


if __name__ == "__main__":
    main()
