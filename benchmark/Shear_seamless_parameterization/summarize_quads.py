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
    # every mesh run (a log), also those whose run wrote no JSON (killed by the timeout)
    for sp in sorted(glob.glob(os.path.join(out, "*.shear.log"))):
        m = os.path.basename(sp)[:-len(".shear.log")]
        s = load(os.path.join(out, m + ".shear.json"))
        i = load(os.path.join(out, m + ".iso.json"))
        rows.append((m, s, i))
    print("| mesh | cones | h | quads iso / shear | mean abs(angle - 90) iso / shear | within 10 deg | "
          "min scaled Jacobian | edge length spread | folded corners extracted -> relaxed, iso / shear | valences off cones (shear) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    def q(d):
        return d["quads"] if d and d.get("quads") and d["quads"].get("ok") else None
    for m, s, i in rows:
        qs, qi = q(s), q(i)
        if qs is None:
            print("| %s | | | no quads (%s) | | | | | | |" % (m, (s or {}).get("error", "no run")))
            continue
        cones = s["runs"][0]["cones"]
        def num(f, x, fmt):
            v = f(x) if x else None
            return fmt % v if v is not None else "-"  # (null: a non-finite value)
        def pair(f, fmt):
            return "%s / %s" % (num(f, qi, fmt), num(f, qs, fmt))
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
        print("| %s | %d | %.4g | %s | %s | %s | %s | %s | %s / %s | %s |" % (
            m, cones, qs["quad_size"], quads_pair(qi, qs),
            pair(lambda x: x["quality"]["mean_angle_deviation_deg"], "%.2f"),
            pair(lambda x: x["quality"]["fraction_within_10_deg"], "%.2f"),
            pair(lambda x: x["quality"]["min_scaled_jacobian"], "%.2f"),
            pair(lambda x: x["quality"]["edge_length_deviation"], "%.2f"),
            folds(qi) if qi else "-", folds(qs), qs.get("valences_off_cones", "")))


if __name__ == "__main__":
    main()
