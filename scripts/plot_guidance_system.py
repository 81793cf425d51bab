#!/usr/bin/python3
"""Plots of the guidance system tests with SPRITE over the link (docs/guidance.md "System tests
with SPRITE"), drawn from the recorded topics of a run database (run.sqlite, table samples):
the flown square (NavSolution track over the plan, GuidanceStatus cross-track error) and the
lost-link episode (distance from home, mode, uplink deliveries, the silence window).

The run directories come from the system test with SKYFED_KEEP_TEST_DIRS=1, e.g.
  SKYFED_KEEP_TEST_DIRS=1 build/bin/test_guidance_sprite_system
  /usr/bin/python3 scripts/plot_guidance_system.py --square /tmp/skyfed-gncsys-square-*/square/run \
      --lost-link /tmp/skyfed-gncsys-lost-*/lost/run
Writes docs/img/guidance_square.png and docs/img/guidance_lost_link.png.
"""
import argparse
import json
import math
import os
import sqlite3

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
IMG = os.path.join(ROOT, "docs", "img")
BOUND_XTE_M = 6.7 + 5.0  # tests/system/test_guidance_sprite_system.cpp, square


def samples(run_dir, topic):
    db = sqlite3.connect(os.path.join(run_dir, "run.sqlite"))
    rows = db.execute(
        "SELECT valid_ns, json FROM samples WHERE topic=? AND key='sprite-1' ORDER BY valid_ns, seq",
        (topic,)).fetchall()
    db.close()
    return [(t / 1e9, json.loads(j)) for t, j in rows]


def plan_of(run_dir):
    """The mission of the run's plan file (copied into the run directory with the scenario)."""
    for root, _, files in os.walk(run_dir):
        if "plan.yaml" in files:
            with open(os.path.join(root, "plan.yaml")) as f:
                return yaml.safe_load(f).get("mission", {})
    return {}


def plot_square(run_dir, out):
    nav = samples(run_dir, "NavSolution")
    status = samples(run_dir, "GuidanceStatus")
    demand = samples(run_dir, "GuidanceDemand")
    mission = plan_of(run_dir)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.8), gridspec_kw={"width_ratios": [1, 1.3]})
    wps = [(0.0, 0.0)] + [(w["north_m"], w["east_m"]) for w in mission.get("waypoints", [])]
    ax.plot([w[1] for w in wps], [w[0] for w in wps], "k--", lw=0.8, label="plan")
    ax.plot([j["position_ned_m"][1] for _, j in nav], [j["position_ned_m"][0] for _, j in nav],
            "b", lw=1.2, label="flown (NavSolution)")
    ax.annotate("", xy=(75, 110), xytext=(75, 80),
                arrowprops={"arrowstyle": "->", "color": "g", "lw": 2})
    ax.text(78, 92, "wind 5 m/s", color="g", fontsize=8)
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(loc="center", fontsize=8)
    ax.set_title("SPRITE over the federation: 150 m square")
    t = [t for t, j in status if j["mode_name"] == "waypoint"]
    xte = [j["cross_track_m"] for _, j in status if j["mode_name"] == "waypoint"]
    bx.plot(t, xte, "b.", ms=1.5, label="cross-track error [m] (GuidanceStatus)")
    bx.axhline(BOUND_XTE_M, color="r", lw=0.8, ls="--", label="test bound ±%.1f m" % BOUND_XTE_M)
    bx.axhline(-BOUND_XTE_M, color="r", lw=0.8, ls="--")
    bx.plot([t for t, _ in demand], [math.degrees(j["pitch_rad"]) for _, j in demand], "g",
            lw=0.6, label="pitch demand [deg]")
    bx.plot([t for t, _ in demand], [math.degrees(j["roll_rad"]) for _, j in demand], "m",
            lw=0.6, label="roll demand [deg]")
    bx.set_xlabel("time [s]")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_lost_link(run_dir, out, silence):
    nav = samples(run_dir, "NavSolution")
    status = samples(run_dir, "GuidanceStatus")
    rx = samples(run_dir, "RadioFrame.uplink.rx")
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True,
                                 gridspec_kw={"height_ratios": [2, 1]})
    ax.plot([t for t, _ in nav], [math.hypot(j["position_ned_m"][0], j["position_ned_m"][1])
                                  for _, j in nav], "b", label="distance from home [m]")
    ax.plot([t for t, _ in status], [j["time_since_uplink_s"] * 10 for _, j in status], "k",
            lw=0.8, label="time since uplink ×10 [s]")
    for a in (ax, bx):
        a.axvspan(silence[0], silence[1], color="orange", alpha=0.2)
        a.grid(alpha=0.3)
    ax.text(silence[0] + 1, 20, "uplink silence", color="darkorange")
    prev = None
    for t, j in status:
        m = j["mode_name"]
        if m != prev:
            ax.axvline(t, color="r", lw=0.6, ls=":")
            ax.text(t + 0.5, ax.get_ylim()[1] * 0.92 if prev else 10, m, color="r", fontsize=7,
                    rotation=90, va="top")
            prev = m
    # Lost-link phases are not in GuidanceStatus: the return home shows as the distance to go
    # jumping from the hold point to home.
    prev_dtg = None
    for t, j in status:
        if j["mode_name"] == "lost_link" and prev_dtg is not None and \
                j["distance_to_go_m"] > prev_dtg + 100:
            ax.axvline(t, color="m", lw=0.8, ls=":")
            ax.text(t + 0.5, 60, "return home", color="m", fontsize=7, rotation=90)
        prev_dtg = j["distance_to_go_m"]
    ax.set_ylabel("m")
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("Lost link with SPRITE over the link: 60 s uplink silence, 20 s timeout, 10 s hold")
    bx.plot([t for t, _ in rx], [1] * len(rx), "g|", ms=12, label="uplink frame delivered (rx)")
    bx.plot([t for t, _ in status], [0.5 if j["mode_name"] == "lost_link" else 0 for _, j in status],
            "r", label="lost_link")
    bx.set_yticks([])
    bx.set_xlabel("time [s]")
    bx.legend(fontsize=8, loc="center left")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--square", required=True, help="run directory of the square test")
    p.add_argument("--lost-link", required=True, help="run directory of the lost-link test")
    p.add_argument("--silence", nargs=2, type=float, default=[40.5, 100.5],
                   help="uplink silence window [s]")
    a = p.parse_args()
    os.makedirs(IMG, exist_ok=True)
    plot_square(a.square, os.path.join(IMG, "guidance_square.png"))
    plot_lost_link(a.lost_link, os.path.join(IMG, "guidance_lost_link.png"), a.silence)


if __name__ == "__main__":
    main()
