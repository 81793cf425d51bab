#!/usr/bin/python3
# `skyfed report RUN_DIR`: a self-contained HTML report and PNG plots from a run directory
# (issue 9 item 3; docs/report.md). Reads run.sqlite (docs/protocol.md "Run directory and run
# database"), summary.json, the scenario bundle and, when present, ground.sqlite (docs/ground.md
# "Archive"). Debian python3 + python3-matplotlib + the sqlite3 module only.
import argparse
import base64
import html
import json
import math
import os
import re
import sqlite3
import sys
import time

EXIT_BAD_INPUT = 2
MAX_POINTS = 4000  # per series after decimation: plenty for a 1000 px wide plot

# Colours: truth is black, what onboard sensors say is blue, what the ground received is orange.
C_TRUTH, C_NAV, C_GROUND, C_DEMAND = "black", "tab:blue", "tab:orange", "tab:red"
L_TRUTH = "truth (VehicleState)"
L_NAV = "onboard sensed (NavSolution)"
L_GROUND = "ground received (telemetry)"

# Fields read per topic in one pass (federates/recorder/sample_json.cpp names them).
def _V3(name):
    return tuple("$.%s[%d]" % (name, i) for i in range(3))


TOPIC_FIELDS = {
    "VehicleState": _V3("position_ned_m") + _V3("velocity_ned_mps") + _V3("attitude_rad") + (
        "$.altitude_m", "$.airspeed_mps"),
    "NavSolution": _V3("position_ned_m") + _V3("velocity_ned_mps") + _V3("attitude_rad") + (
        "$.altitude_m",),
    "LinkStats": ("$.offered_bytes", "$.delivered_bytes", "$.rate_bps", "$.queued_bytes",
                  "$.dropped_queue_frames", "$.dropped_loss_frames", "$.dropped_silence_frames",
                  "$.dropped_los_frames", "$.offered_frames", "$.delivered_frames"),
}


class RunData:
    """Read-only access to a run directory: run.sqlite, summary.json, bundle, ground.sqlite."""

    def __init__(self, run_dir):
        self.dir = run_dir
        self.db = sqlite3.connect("file:" + os.path.join(run_dir, "run.sqlite") + "?mode=ro",
                                  uri=True)
        self.summary = {}
        path = os.path.join(run_dir, "summary.json")
        if os.path.exists(path):
            with open(path) as f:
                self.summary = json.load(f)
        self.topics = {t: n for t, n in self.db.execute(
            "SELECT topic, COUNT(*) FROM samples GROUP BY topic")}
        self.meta = dict(self.db.execute("SELECT key, value FROM meta"))
        gpath = os.path.join(run_dir, "ground.sqlite")
        self.ground = None
        if os.path.exists(gpath):
            self.ground = sqlite3.connect("file:" + gpath + "?mode=ro", uri=True)
        self.scenario_path, self.scenario = find_scenario(os.path.join(run_dir, "scenario"))
        keys = [k for (k,) in self.db.execute(
            "SELECT DISTINCT key FROM samples WHERE topic IN ('VehicleState','NavSolution',"
            "'GuidanceStatus','GuidanceDemand') ORDER BY key")]
        self.vehicle = keys[0] if keys else None
        self.other_vehicles = keys[1:]
        self._cache = {}

    def has(self, topic):
        return self.topics.get(topic, 0) > 0

    def series(self, topic, fields, where="", params=()):
        """Rows (t_s, field values...) of `topic` for the report's vehicle, ordered by valid
        time, decimated in SQL to about MAX_POINTS rows (the first sample of each time bucket,
        and the last sample). `fields` are json paths ('$.altitude_m', '$.position_ned_m[0]').
        Topics in TOPIC_FIELDS are read once with all their fields and then projected."""
        wanted = TOPIC_FIELDS.get(topic, ())
        if not all(f in wanted for f in fields):
            wanted = tuple(fields)
        cache_key = (topic, where, tuple(params), wanted)
        if cache_key not in self._cache:
            self._cache[cache_key] = self._read(topic, wanted, where, params)
        rows = self._cache[cache_key]
        idx = [wanted.index(f) + 1 for f in fields]
        return [(r[0],) + tuple(r[i] for i in idx) for r in rows]

    def _read(self, topic, fields, where, params):
        cond = "topic=?" + (" AND key=?" if self.vehicle else "") + (
            " AND " + where if where else "")
        args = (topic,) + ((self.vehicle,) if self.vehicle else ()) + tuple(params)
        n, t0, t1, last_id = self.db.execute(
            "SELECT COUNT(*), MIN(valid_ns), MAX(valid_ns), MAX(id) FROM samples WHERE " + cond,
            args).fetchone()
        if not n:
            return []
        bucket_ns = max(1, (t1 - t0) // MAX_POINTS + 1) if n > MAX_POINTS else 1
        cols = ", ".join("json_extract(json, '%s')" % f for f in fields)
        sql = ("SELECT valid_ns, %s FROM samples WHERE id IN (SELECT MIN(id) FROM samples "
               "WHERE %s GROUP BY valid_ns / ?) OR id = ? ORDER BY valid_ns, id" % (cols, cond))
        rows = self.db.execute(sql, args + (bucket_ns, last_id)).fetchall()
        return [(r[0] / 1e9,) + tuple(r[1:]) for r in rows]

    def transitions(self, topic, field, where="", params=()):
        """(t_s, value) at the first sample and at every change of `field` (exact, no
        decimation), plus the time of the last sample."""
        cache_key = ("transitions", topic, field, where, tuple(params))
        if cache_key not in self._cache:
            self._cache[cache_key] = self._transitions(topic, field, where, params)
        return self._cache[cache_key]

    def _transitions(self, topic, field, where, params):
        cond = "topic=?" + (" AND key=?" if self.vehicle else "") + (
            " AND " + where if where else "")
        args = (topic,) + ((self.vehicle,) if self.vehicle else ()) + tuple(params)
        sql = ("SELECT valid_ns, v FROM (SELECT valid_ns, json_extract(json, '%s') AS v, "
               "LAG(json_extract(json, '%s')) OVER (ORDER BY valid_ns, id) AS p FROM samples "
               "WHERE %s) WHERE p IS NULL OR v IS NOT p ORDER BY valid_ns" % (field, field, cond))
        rows = [(t / 1e9, v) for t, v in self.db.execute(sql, args)]
        last = self.db.execute("SELECT MAX(valid_ns) FROM samples WHERE " + cond, args).fetchone()
        return rows, (last[0] / 1e9 if last[0] is not None else None)

    def end_s(self):
        if "duration_ns" in self.meta:
            return int(self.meta["duration_ns"]) / 1e9
        return self.summary.get("sim_time_s", 0.0)


def find_scenario(bundle_dir):
    """The bundled scenario file (the YAML with a `federates:` section) and its parsed text."""
    if not os.path.isdir(bundle_dir):
        return None, {}
    for name in sorted(os.listdir(bundle_dir)):
        path = os.path.join(bundle_dir, name)
        if not name.endswith((".yaml", ".yml")) or not os.path.isfile(path):
            continue
        with open(path) as f:
            text = f.read()
        if re.search(r"^federates:", text, re.M):
            return path, load_yaml(text)
    return None, {}


def load_yaml(text):
    """PyYAML when installed; otherwise only what the report needs, found by pattern (the keys
    guidance.plan and telemetry.dictionary)."""
    try:
        import yaml
        return yaml.safe_load(text) or {}
    except ImportError:
        pass
    except Exception:
        return {}
    out = {}
    for section, key in (("guidance", "plan"), ("telemetry", "dictionary")):
        m = re.search(r"^%s:\s*\n((?:[ \t]+.*\n?)*)" % section, text, re.M)
        if m:
            k = re.search(r"^\s+%s:\s*(\S+)" % key, m.group(1), re.M)
            if k:
                out.setdefault(section, {})[key] = k.group(1).strip("'\"")
    return out


def read_plan(path):
    """Home and waypoints (north_m, east_m) of a guidance plan file (docs/guidance.md)."""
    with open(path) as f:
        text = f.read()
    try:
        import yaml
        mission = (yaml.safe_load(text) or {}).get("mission", {})
        home = mission.get("home", {})
        wps = [(float(w["north_m"]), float(w["east_m"])) for w in mission.get("waypoints", [])]
        return (float(home.get("north_m", 0)), float(home.get("east_m", 0))), wps
    except ImportError:
        pass
    pairs = []
    for m in re.finditer(r"\{([^}]*)\}", text):
        n = re.search(r"north_m:\s*([-0-9.eE+]+)", m.group(1))
        e = re.search(r"east_m:\s*([-0-9.eE+]+)", m.group(1))
        if n and e:
            pairs.append((m.start(), float(n.group(1)), float(e.group(1))))
    home_at = text.find("home:")
    home = next(((n, e) for pos, n, e in pairs if pos > home_at >= 0 and
                 text.rfind("\n", 0, pos) < home_at), (0.0, 0.0))
    wp_at = text.find("waypoints:")
    wps = [(n, e) for pos, n, e in pairs if wp_at >= 0 and pos > wp_at]
    return home, wps


def resolve_bundle_file(run, name):
    """A file the scenario names, as bundled (relative names) or at its absolute path."""
    if not name or not run.scenario_path:
        return None
    path = name if os.path.isabs(name) else os.path.join(os.path.dirname(run.scenario_path), name)
    return path if os.path.isfile(path) else None


def packet_names(run):
    """apid -> packet name from the telemetry dictionary the scenario names, when readable."""
    path = resolve_bundle_file(run, (run.scenario.get("telemetry") or {}).get("dictionary"))
    if not path:
        return {}
    with open(path) as f:
        text = f.read()
    out = {}
    for m in re.finditer(r"-\s*name:\s*(\w+)\s*\n\s*apid:\s*(0x[0-9a-fA-F]+|\d+)", text):
        out[int(m.group(2), 0)] = m.group(1)
    return out


# ---------------------------------------------------------------- plotting helpers

def plt_module():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"figure.dpi": 100, "font.size": 9, "axes.grid": True,
                         "grid.alpha": 0.3, "legend.fontsize": 8})
    return plt


def col(rows, i):
    return [r[i] for r in rows]


def shade(ax, windows, label=None):
    for k, (a, b) in enumerate(windows):
        ax.axvspan(a, b, color="tab:gray", alpha=0.25, lw=0,
                   label=label if (label and k == 0) else None)


def windows_from_transitions(trans, last_t):
    """[(start, end)] where the value is true."""
    out, start = [], None
    for t, v in trans:
        if v and start is None:
            start = t
        elif not v and start is not None:
            out.append((start, t))
            start = None
    if start is not None:
        out.append((start, last_t if last_t is not None else start))
    return out


def deg(v):
    return None if v is None else math.degrees(v)


def wrap_deg(v):
    return None if v is None else (v + 180.0) % 360.0 - 180.0


def plot_angle(ax, t, values, *args, **kw):
    """Plot wrapped angles [deg] with breaks at the wraps (see break_wraps)."""
    tt, vv = [], []
    for x, v in zip(t, values):
        if vv and v is not None and not math.isnan(vv[-1]) and abs(v - vv[-1]) > 180.0:
            tt.append(x)
            vv.append(float("nan"))
        tt.append(x)
        vv.append(float("nan") if v is None else v)
    return ax.plot(tt, vv, *args, **kw)


def moving_rate_bps(t, cumulative_bytes, window_s):
    """Bit rate over the trailing `window_s` from a cumulative byte counter; NaN until a whole
    window of history exists (a shorter one would turn the first frame into a spike)."""
    out, j = [], 0
    for k in range(len(t)):
        while j < k and t[k] - t[j + 1] >= window_s:
            j += 1
        dt = t[k] - t[j]
        out.append((cumulative_bytes[k] - cumulative_bytes[j]) * 8 / dt
                   if dt >= window_s * (1 - 1e-9) else float("nan"))
    return out


class Report:
    def __init__(self, run, out_dir):
        self.run = run
        self.out = out_dir
        self.sections = []  # (id, title, html)
        self.pngs = []
        self.plt = plt_module()
        self._silence = None
        self._ground_params = None

    # -- output
    def save(self, fig, name):
        path = os.path.join(self.out, name + ".png")
        fig.savefig(path)
        self.plt.close(fig)
        self.pngs.append(path)
        with open(path, "rb") as f:
            data = base64.b64encode(f.read()).decode()
        return '<img alt="%s" src="data:image/png;base64,%s">' % (html.escape(name), data)

    def section(self, sid, title, body):
        self.sections.append((sid, title, body, False))

    def absent(self, sid, title, why):
        self.sections.append((sid, title, '<p class="note">%s</p>' % html.escape(why), True))

    # -- shared data
    def silence_windows(self):
        """{direction: [(start_s, end_s)]} from LinkStats (or RadioStatus) silence flags."""
        if self._silence is None:
            self._silence = {}
            topic = "LinkStats" if self.run.has("LinkStats") else (
                "RadioStatus" if self.run.has("RadioStatus") else None)
            if topic:
                for d in ("downlink", "uplink"):
                    trans, last = self.run.transitions(topic, "$.silence",
                                                       "json_extract(json,'$.direction')=?", (d,))
                    if trans:
                        self._silence[d] = windows_from_transitions(trans, last)
        return self._silence

    def any_silence(self):
        w = self.silence_windows()
        return w.get("downlink", []) or w.get("uplink", [])

    def ground_param(self, name):
        """(onboard_s, ground_s, value, stored) of one decoded parameter, live and played back."""
        g = self.run.ground
        n = g.execute("SELECT COUNT(*) FROM parameters WHERE name=?", (name,)).fetchone()[0]
        every = max(1, math.ceil(n / MAX_POINTS))
        rows = g.execute(
            "SELECT onboard_time_ns, ground_time_ns, value, stored FROM (SELECT *, ROW_NUMBER() "
            "OVER (ORDER BY onboard_time_ns) AS rn FROM parameters WHERE name=?) "
            "WHERE (rn - 1) % ? = 0 ORDER BY onboard_time_ns", (name, every)).fetchall()
        return [(a / 1e9, b / 1e9, v, s) for a, b, v, s in rows]

    def ground_names(self):
        if self._ground_params is None:
            self._ground_params = set()
            if self.run.ground:
                self._ground_params = {n for (n,) in self.run.ground.execute(
                    "SELECT DISTINCT name FROM parameters")}
        return self._ground_params

    def first_ground(self, *names):
        have = self.ground_names()
        return next((n for n in names if n in have), None)

    # -- sections
    def header(self):
        s, r = self.run.summary, self.run
        rows = []

        def row(label, key, value, unit=""):
            # data-value: summary.json's value exactly; the cell text: floats to 6 digits.
            text = "%.6g" % value if isinstance(value, float) else str(value)
            rows.append('<tr><th>%s</th><td data-summary="%s" data-value="%s">%s</td><td>%s'
                        '</td></tr>' % (html.escape(label), html.escape(key),
                                        html.escape(json.dumps(value)), html.escape(text),
                                        html.escape(unit)))

        if not s:
            self.sections.append(("header", "Run", '<p class="note">summary.json is absent: '
                                  'the run did not finish writing it.</p>', True))
            return
        row("scenario", "scenario", s.get("scenario", ""))
        row("seed", "seed", s.get("seed", ""))
        outcome = s.get("outcome", "")
        row("outcome", "outcome", outcome)
        if s.get("reason"):
            row("reason", "reason", s["reason"])
        row("mode", "mode", s.get("mode", ""))
        row("pacing", "pacing", s.get("pacing", ""))
        row("simulated duration", "sim_time_s", s.get("sim_time_s", ""), "s")
        row("steps completed", "steps_completed", s.get("steps_completed", ""))
        row("steps total", "steps_total", s.get("steps_total", ""))
        row("step", "step_ns", s.get("step_ns", ""), "ns")
        row("wall time", "wall_time_s", s.get("wall_time_s", ""), "s")
        row("speed versus real time", "speed_vs_realtime", s.get("speed_vs_realtime", ""), "x")
        row("overruns", "overruns.count", (s.get("overruns") or {}).get("count", ""))
        row("overall digest", "digest", s.get("digest", ""))
        fed_rows = []
        for name, f in (s.get("federates") or {}).items():
            fed_rows.append(
                '<tr><td>%s</td><td data-federate-digest="%s">%s</td><td>%s</td><td>%s</td>'
                '<td>%s</td><td>%s</td></tr>' % (
                    html.escape(name), html.escape(name), html.escape(str(f.get("digest", ""))),
                    f.get("samples_published", ""), f.get("steps", ""),
                    "yes" if f.get("ok") else "no", html.escape(str(f.get("error", "")))))
        cls = "ok" if outcome == "finished" else "bad"
        body = ('<p class="outcome %s">%s</p><div class="row"><div><table class="kv">%s'
                '</table></div><div><h3>Federates</h3><table><tr><th>federate</th><th>digest'
                '</th><th>samples published</th><th>steps</th><th>ok</th><th>error</th></tr>%s'
                '</table></div></div>' % (
                    cls, html.escape(outcome), "".join(rows), "".join(fed_rows)))
        topics = ", ".join("%s (%d)" % (t, n) for t, n in sorted(r.topics.items()))
        body += '<p class="small">Recorded topics: %s.</p>' % html.escape(topics or "none")
        if r.other_vehicles:
            body += '<p class="note">Vehicle plots show %s; also recorded: %s.</p>' % (
                html.escape(r.vehicle), html.escape(", ".join(r.other_vehicles)))
        self.sections.append(("header", "Run", body, False))

    def state_series(self, fields_vs, fields_nav):
        run = self.run
        vs = run.series("VehicleState", fields_vs) if run.has("VehicleState") else []
        nav = run.series("NavSolution", fields_nav) if run.has("NavSolution") else []
        return vs, nav

    def position(self):
        run = self.run
        if not (run.has("VehicleState") or run.has("NavSolution")):
            return self.absent("position", "Position", "No VehicleState or NavSolution topic in "
                               "this run: no position history.")
        vs, nav = self.state_series(("$.position_ned_m[0]", "$.position_ned_m[1]", "$.altitude_m"),
                                    ("$.position_ned_m[0]", "$.position_ned_m[1]", "$.altitude_m"))
        gnames = [self.first_ground("body/x_m", "nav/north_m"),
                  self.first_ground("body/y_m", "nav/east_m"),
                  self.first_ground("body/altitude_m", "nav/altitude_m")]
        fig, axes = self.plt.subplots(3, 1, figsize=(10, 7), sharex=True)
        for i, (ax, label) in enumerate(zip(axes, ("north [m]", "east [m]", "altitude [m]"))):
            if vs:
                ax.plot(col(vs, 0), col(vs, i + 1), color=C_TRUTH, lw=1.2, label=L_TRUTH)
            if nav:
                ax.plot(col(nav, 0), col(nav, i + 1), color=C_NAV, lw=0.8, ls="--", label=L_NAV)
            if gnames[i]:
                g = self.ground_param(gnames[i])
                ax.plot(col(g, 0), col(g, 2), ".", ms=2, color=C_GROUND,
                        label=L_GROUND + " at onboard time")
            shade(ax, self.any_silence(), "radio silence")
            ax.set_ylabel(label)
        axes[0].legend(loc="best")
        axes[-1].set_xlabel("simulated time [s]")
        axes[0].set_title("Position (north-east-down origin; altitude positive up)")
        fig.tight_layout()
        self.section("position", "Position", self.save(fig, "position") + self.sources(
            "VehicleState.position_ned_m, altitude_m", "NavSolution", gnames))

    def attitude(self):
        run = self.run
        if not (run.has("VehicleState") or run.has("NavSolution")):
            return self.absent("attitude", "Attitude", "No VehicleState or NavSolution topic in "
                               "this run: no attitude history.")
        f = ("$.attitude_rad[0]", "$.attitude_rad[1]", "$.attitude_rad[2]")
        vs, nav = self.state_series(f, f)
        gnames = [self.first_ground("body/phi_rad"), self.first_ground("body/theta_rad"),
                  self.first_ground("body/psi_rad")]
        gdeg = [self.first_ground("att/roll_deg"), self.first_ground("att/pitch_deg"),
                self.first_ground("att/yaw_deg")]
        fig, axes = self.plt.subplots(3, 1, figsize=(10, 7), sharex=True)
        labels = ("roll (bank) [deg]", "pitch (inclination) [deg]", "yaw (azimuth) [deg]")
        for i, (ax, label) in enumerate(zip(axes, labels)):
            conv = wrap_deg if i == 2 else (lambda v: v)
            if vs:
                plot_angle(ax, col(vs, 0), [conv(deg(v)) for v in col(vs, i + 1)],
                           color=C_TRUTH, lw=1.2, label=L_TRUTH)
            if nav:
                plot_angle(ax, col(nav, 0), [conv(deg(v)) for v in col(nav, i + 1)],
                           color=C_NAV, lw=0.8, ls="--", label=L_NAV)
            if gnames[i] or gdeg[i]:
                g = self.ground_param(gnames[i] or gdeg[i])
                vals = [deg(v) for v in col(g, 2)] if gnames[i] else col(g, 2)
                ax.plot(col(g, 0), [conv(v) for v in vals], ".", ms=2, color=C_GROUND,
                        label=L_GROUND + " at onboard time")
            shade(ax, self.any_silence(), "radio silence")
            ax.set_ylabel(label)
        axes[0].legend(loc="best")
        axes[-1].set_xlabel("simulated time [s]")
        axes[0].set_title("Attitude angles (z-y-x: bank, inclination, azimuth)")
        fig.tight_layout()
        self.section("attitude", "Attitude", self.save(fig, "attitude") + self.sources(
            "VehicleState.attitude_rad", "NavSolution.attitude_rad",
            [a or b for a, b in zip(gnames, gdeg)]))

    def speeds(self):
        run = self.run
        if not (run.has("VehicleState") or run.has("NavSolution")):
            return self.absent("speeds", "Speeds", "No VehicleState or NavSolution topic in this "
                               "run: no speed history.")
        vs, nav = self.state_series(
            ("$.velocity_ned_mps[0]", "$.velocity_ned_mps[1]", "$.velocity_ned_mps[2]",
             "$.airspeed_mps"),
            ("$.velocity_ned_mps[0]", "$.velocity_ned_mps[1]", "$.velocity_ned_mps[2]"))
        fig, axes = self.plt.subplots(2, 1, figsize=(10, 5.5), sharex=True)
        for rows, color, label, ls in ((vs, C_TRUTH, L_TRUTH, "-"), (nav, C_NAV, L_NAV, "--")):
            if not rows:
                continue
            t = col(rows, 0)
            gs = [math.hypot(a, b) for a, b in zip(col(rows, 1), col(rows, 2))]
            axes[0].plot(t, gs, color=color, ls=ls, lw=1, label="ground speed, " + label)
            axes[1].plot(t, [-v for v in col(rows, 3)], color=color, ls=ls, lw=1,
                         label="climb rate (-v_down), " + label)
        if vs:
            axes[0].plot(col(vs, 0), col(vs, 4), color="tab:green", lw=1,
                         label="airspeed, " + L_TRUTH)
        gair = self.first_ground("air/airspeed_mps")
        if gair:
            g = self.ground_param(gair)
            axes[0].plot(col(g, 0), col(g, 2), ".", ms=2, color=C_GROUND,
                         label="airspeed, " + L_GROUND)
        gvd = self.first_ground("body/vd_mps")
        if gvd:
            g = self.ground_param(gvd)
            axes[1].plot(col(g, 0), [-v for v in col(g, 2)], ".", ms=2, color=C_GROUND,
                         label="climb rate, " + L_GROUND)
        for ax in axes:
            shade(ax, self.any_silence(), "radio silence")
            ax.legend(loc="best")
        axes[0].set_ylabel("speed [m/s]")
        axes[1].set_ylabel("vertical speed, up [m/s]")
        axes[1].set_xlabel("simulated time [s]")
        axes[0].set_title("Ground speed, airspeed and vertical speed")
        fig.tight_layout()
        self.section("speeds", "Speeds", self.save(fig, "speeds") + self.sources(
            "VehicleState.velocity_ned_mps, airspeed_mps", "NavSolution.velocity_ned_mps",
            [gair, gvd]))

    def demands(self):
        run = self.run
        if not run.has("GuidanceDemand"):
            return self.absent("demands", "Demands versus achieved",
                               "No GuidanceDemand topic in this run (no guidance federate).")
        dem = run.series("GuidanceDemand", ("$.roll_rad", "$.pitch_rad", "$.heading_rad",
                                            "$.altitude_m"))
        achieved_topic = "VehicleState" if run.has("VehicleState") else (
            "NavSolution" if run.has("NavSolution") else None)
        ach = run.series(achieved_topic, ("$.attitude_rad[0]", "$.attitude_rad[1]",
                                          "$.attitude_rad[2]", "$.altitude_m")) \
            if achieved_topic else []
        ach_label = "achieved, " + (L_TRUTH if achieved_topic == "VehicleState" else L_NAV)
        fig, axes = self.plt.subplots(4, 1, figsize=(10, 8.5), sharex=True)
        labels = ("roll [deg]", "pitch [deg]", "heading [deg]", "altitude [m]")
        for i, (ax, label) in enumerate(zip(axes, labels)):
            if i < 3:
                conv = (lambda v: wrap_deg(deg(v))) if i == 2 else deg
            else:
                conv = (lambda v: v)
            plot_angle(ax, col(dem, 0), [conv(v) for v in col(dem, i + 1)], color=C_DEMAND,
                       lw=1, label="demand (GuidanceDemand)")
            if ach:
                plot_angle(ax, col(ach, 0), [conv(v) for v in col(ach, i + 1)],
                           color=C_TRUTH if achieved_topic == "VehicleState" else C_NAV, lw=1,
                           label=ach_label)
            shade(ax, self.any_silence(), "radio silence")
            ax.set_ylabel(label)
        axes[0].legend(loc="best")
        axes[-1].set_xlabel("simulated time [s]")
        axes[0].set_title("Guidance demands versus achieved")
        fig.tight_layout()
        self.section("demands", "Demands versus achieved", self.save(fig, "demands") +
                     '<p class="small">Demand: GuidanceDemand roll_rad, pitch_rad, heading_rad, '
                     'altitude_m. Achieved: %s attitude_rad, altitude_m.</p>' %
                     html.escape(achieved_topic or "none"))

    def actuators(self):
        run = self.run
        rotor_fields = []
        if run.has("VehicleState"):
            row = run.db.execute("SELECT json FROM samples WHERE topic='VehicleState' LIMIT 1"
                                 ).fetchone()
            if row:
                rotor_fields = sorted(k for k, v in json.loads(row[0]).items()
                                      if "rotor" in k and isinstance(v, (int, float)))
        fcs = sorted(n for n in self.ground_names() if n.startswith(("fcs/", "rotor/")))
        if not rotor_fields and not fcs:
            why = ("No rotor or actuator quantity recorded: VehicleState carries no rotor fields "
                   "(idl/vehicle.idl)")
            why += (", and ground.sqlite has no fcs/* parameters." if run.ground else
                    ", and there is no ground.sqlite (no ground federate ran).")
            return self.absent("actuators", "Rotor and actuator quantities", why)
        n = (1 if rotor_fields else 0) + (1 if fcs else 0)
        fig, axes = self.plt.subplots(n, 1, figsize=(10, max(5.0, 3.2 * n + 0.5)), sharex=True,
                                      squeeze=False)
        axes = [a[0] for a in axes]
        k = 0
        if rotor_fields:
            rows = run.series("VehicleState", ["$." + f for f in rotor_fields])
            for i, f in enumerate(rotor_fields):
                axes[k].plot(col(rows, 0), col(rows, i + 1), lw=1, label=f + " (truth)")
            axes[k].set_ylabel("rotor quantities [field units]")
            axes[k].legend(loc="best")
            k += 1
        if fcs:
            for name in fcs:
                g = self.ground_param(name)
                unit = run.ground.execute("SELECT unit FROM parameters WHERE name=? LIMIT 1",
                                          (name,)).fetchone()[0]
                axes[k].plot(col(g, 0), col(g, 2), ".-", ms=2, lw=0.6,
                             label="%s [%s], %s" % (name, unit, L_GROUND))
            axes[k].set_ylabel("servo voltage [V]")
            axes[k].legend(loc="best")
        for ax in axes:
            shade(ax, self.any_silence(), "radio silence")
        axes[-1].set_xlabel("simulated (onboard) time [s]")
        axes[0].set_title("Rotor and actuator quantities")
        fig.tight_layout()
        note = "VehicleState rotor fields: %s. Ground archive parameters: %s." % (
            ", ".join(rotor_fields) or "none (idl/vehicle.idl has none)", ", ".join(fcs) or "none")
        self.section("actuators", "Rotor and actuator quantities",
                     self.save(fig, "actuators") + '<p class="small">%s</p>' % html.escape(note))

    def track(self):
        run = self.run
        if not (run.has("VehicleState") or run.has("NavSolution")):
            return self.absent("track", "Track over the plan", "No VehicleState or NavSolution "
                               "topic in this run: no track.")
        f = ("$.position_ned_m[0]", "$.position_ned_m[1]")
        vs, nav = self.state_series(f, f)
        plan_name = (run.scenario.get("guidance") or {}).get("plan")
        plan_path = resolve_bundle_file(run, plan_name)
        fig, ax = self.plt.subplots(figsize=(8, 7))
        if plan_path:
            home, wps = read_plan(plan_path)
            pts = [home] + wps
            ax.plot([p[1] for p in pts], [p[0] for p in pts], "s--", color="tab:green", ms=6,
                    lw=1, label="plan (home, waypoints)")
            for i, (n, e) in enumerate(wps):
                ax.annotate(str(i), (e, n), textcoords="offset points", xytext=(5, 5),
                            color="tab:green")
        if vs:
            ax.plot(col(vs, 2), col(vs, 1), color=C_TRUTH, lw=1.2, label=L_TRUTH)
            ax.plot(vs[0][2], vs[0][1], "o", color=C_TRUTH, label="start")
            ax.plot(vs[-1][2], vs[-1][1], "x", color=C_TRUTH, ms=9, label="end")
        if nav:
            ax.plot(col(nav, 2), col(nav, 1), color=C_NAV, lw=0.8, ls="--", label=L_NAV)
        gn, ge = self.first_ground("body/x_m", "nav/north_m"), self.first_ground("body/y_m",
                                                                                 "nav/east_m")
        if gn and ge:
            a, b = self.ground_param(gn), self.ground_param(ge)
            m = min(len(a), len(b))
            ax.plot(col(b, 2)[:m], col(a, 2)[:m], ".", ms=2, color=C_GROUND, label=L_GROUND)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("east [m]")
        ax.set_ylabel("north [m]")
        ax.set_title("North-east track" + (" over the plan" if plan_path else ""))
        ax.legend(loc="best")
        fig.tight_layout()
        note = ("Plan: %s (guidance.plan in the scenario)." % os.path.basename(plan_path)
                if plan_path else "No plan: the scenario names no guidance.plan"
                + (" (%s not found in the bundle)" % plan_name if plan_name else "") + ".")
        self.section("track", "Track over the plan",
                     self.save(fig, "track") + '<p class="small">%s</p>' % html.escape(note))

    def modes(self):
        run = self.run
        if not run.has("GuidanceStatus"):
            return self.absent("modes", "Guidance mode timeline",
                               "No GuidanceStatus topic in this run (no guidance federate).")
        trans, last = run.transitions("GuidanceStatus", "$.mode_name")
        wp = run.series("GuidanceStatus", ("$.waypoint", "$.cross_track_m",
                                           "$.time_since_uplink_s"))
        names = []
        for _, m in trans:
            if m not in names:
                names.append(m)
        fig, axes = self.plt.subplots(3, 1, figsize=(10, 6), sharex=True,
                                      gridspec_kw={"height_ratios": [1.2, 1, 1]})
        cmap = self.plt.get_cmap("tab10")
        for i, (t, m) in enumerate(trans):
            end = trans[i + 1][0] if i + 1 < len(trans) else last
            axes[0].broken_barh([(t, max(end - t, 1e-9))], (names.index(m) - 0.4, 0.8),
                                color=cmap(names.index(m) % 10))
        axes[0].set_yticks(range(len(names)))
        axes[0].set_yticklabels(names)
        axes[0].set_ylim(-0.6, len(names) - 0.4)
        axes[0].set_ylabel("mode_name")
        axes[0].set_title("Guidance mode (GuidanceStatus), active waypoint, cross-track error")
        axes[1].plot(col(wp, 0), col(wp, 1), drawstyle="steps-post", color="tab:green",
                     label="active waypoint index (-1: none)")
        axes[1].set_ylabel("waypoint [-]")
        from matplotlib.ticker import MaxNLocator
        axes[1].yaxis.set_major_locator(MaxNLocator(integer=True))
        ax2 = axes[1].twinx()
        ax2.plot(col(wp, 0), col(wp, 2), color="tab:purple", lw=0.8, label="cross track [m]")
        ax2.set_ylabel("cross track [m]")
        ax2.grid(False)
        axes[1].legend(loc="upper left")
        ax2.legend(loc="upper right")
        axes[2].plot(col(wp, 0), col(wp, 3), color="tab:brown", lw=1)
        axes[2].set_ylabel("time since uplink [s]")
        axes[-1].set_xlabel("simulated time [s]")
        for ax in axes:
            shade(ax, self.any_silence())
        fig.tight_layout()
        rows = "".join("<tr><td>%.3f</td><td>%s</td></tr>" % (t, html.escape(str(m)))
                       for t, m in trans)
        self.section("modes", "Guidance mode timeline", self.save(fig, "modes") +
                     '<table class="narrow"><tr><th>from t [s]</th><th>mode_name</th></tr>%s'
                     '</table>' % rows)

    def link(self):
        run = self.run
        if not (run.has("LinkStats") or run.has("RadioStatus")):
            return self.absent("link", "Radio link", "No LinkStats or RadioStatus topic in this "
                               "run (no link federate).")
        dirs = ("downlink", "uplink")
        fig, axes = self.plt.subplots(3, 2, figsize=(12, 8), sharex=True)
        where = "json_extract(json,'$.direction')=?"
        totals = []
        for j, d in enumerate(dirs):
            ls = run.series("LinkStats", (
                "$.offered_bytes", "$.delivered_bytes", "$.rate_bps", "$.queued_bytes",
                "$.dropped_queue_frames", "$.dropped_loss_frames", "$.dropped_silence_frames",
                "$.dropped_los_frames", "$.offered_frames", "$.delivered_frames"),
                where, (d,)) if run.has("LinkStats") else []
            rs = run.series("RadioStatus", ("$.queue_bytes", "$.queue_capacity_bytes"), where,
                            (d,)) if run.has("RadioStatus") else []
            ax = axes[0][j]
            if len(ls) > 1:
                t = col(ls, 0)
                window = max(1.0, 2 * (t[-1] - t[0]) / (len(t) - 1))
                for idx, label, color in ((1, "offered", "tab:blue"), (2, "delivered",
                                                                        "tab:green")):
                    ax.plot(t, moving_rate_bps(t, col(ls, idx), window), lw=0.9, color=color,
                            label="%s payload [bit/s]" % label)
                ax.plot(t, col(ls, 3), color="black", lw=0.8, ls=":", label="channel rate_bps")
                last = ls[-1]
                totals.append((d, last[9], last[10], last[5], last[6], last[7], last[8]))
            ax.set_title("%s: throughput (trailing %s s mean)" % (
                d, "%g" % window if len(ls) > 1 else "1"))
            ax.set_ylabel("bit/s")
            ax = axes[1][j]
            if ls:
                ax.plot(col(ls, 0), col(ls, 4), color="tab:blue", lw=1,
                        label="queued bytes (LinkStats)")
            if rs:
                ax.plot(col(rs, 0), col(rs, 1), color="tab:orange", lw=0.8, ls="--",
                        label="modem queue bytes (RadioStatus)")
                cap = [c for c in col(rs, 2) if c]
            ax.set_title("%s: queue%s" % (d, " (capacity %d bytes)" % max(cap) if rs and cap
                                          else ""))
            ax.set_ylabel("bytes")
            ax = axes[2][j]
            if ls:
                for idx, label in ((5, "queue full"), (6, "loss"), (7, "silence"),
                                   (8, "no line of sight")):
                    ax.plot(col(ls, 0), col(ls, idx), lw=1, drawstyle="steps-post",
                            label="dropped: " + label)
            ax.set_title("%s: frames lost (cumulative, by cause)" % d)
            ax.set_ylabel("frames")
            ax.set_xlabel("simulated time [s]")
            for ax in (axes[0][j], axes[1][j], axes[2][j]):
                shade(ax, self.silence_windows().get(d, []), "silence")
                ax.legend(loc="best")
        fig.tight_layout()
        win = []
        for d in dirs:
            for a, b in self.silence_windows().get(d, []):
                win.append("<tr><td>%s</td><td>%.3f</td><td>%.3f</td><td>%.3f</td></tr>" % (
                    d, a, b, b - a))
        tot = "".join("<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td>"
                      "<td>%s</td></tr>" % t for t in totals)
        body = self.save(fig, "link")
        body += ('<h3>Totals at the end (LinkStats)</h3><table class="narrow"><tr><th>direction'
                 '</th><th>offered frames</th><th>delivered frames</th><th>dropped: queue full'
                 '</th><th>loss</th><th>silence</th><th>no line of sight</th></tr>%s</table>' % tot)
        body += ('<h3>Silence windows</h3>' + (
            '<table class="narrow"><tr><th>direction</th><th>from [s]</th><th>to [s]</th>'
            '<th>length [s]</th></tr>%s</table>' % "".join(win) if win else
            '<p class="note">No radio silence in this run.</p>'))
        self.section("link", "Radio link", body)

    def staleness(self):
        run = self.run
        g = run.ground
        if not g:
            return self.absent("staleness", "Telemetry staleness at the ground",
                               "No ground.sqlite in the run directory (no ground federate ran): "
                               "no ground receive times.")
        names = packet_names(run)
        apids = [a for (a,) in g.execute("SELECT DISTINCT apid FROM packets ORDER BY apid")]
        if not apids:
            return self.absent("staleness", "Telemetry staleness at the ground",
                               "ground.sqlite holds no packets.")
        nav = g.execute("SELECT p.apid FROM packets p JOIN parameters q ON q.packet_id = p.id "
                        "WHERE q.name IN ('body/x_m', 'body/altitude_m', 'nav/north_m') "
                        "LIMIT 1").fetchone()
        nav_apid = nav[0] if nav else g.execute(
            "SELECT apid FROM packets GROUP BY apid ORDER BY COUNT(*) DESC LIMIT 1").fetchone()[0]

        def label(a):
            return "%s (apid 0x%03x)" % (names.get(a, "apid"), a) if a in names else "apid 0x%03x" % a

        fig, axes = self.plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
        for a in apids:
            n = g.execute("SELECT COUNT(*) FROM packets WHERE apid=?", (a,)).fetchone()[0]
            every = max(1, math.ceil(n / MAX_POINTS))
            rows = g.execute(
                "SELECT ground_time_ns, onboard_time_ns, stored FROM (SELECT *, ROW_NUMBER() "
                "OVER (ORDER BY ground_time_ns) AS rn FROM packets WHERE apid=?) "
                "WHERE (rn - 1) % ? = 0", (a, every)).fetchall()
            live = [(gt / 1e9, (gt - ot) / 1e9) for gt, ot, s in rows if not s]
            stored = [(gt / 1e9, (gt - ot) / 1e9) for gt, ot, s in rows if s]
            line, = axes[0].plot(col(live, 0), col(live, 1), ".", ms=2.5, label=label(a))
            if stored:
                axes[0].plot(col(stored, 0), col(stored, 1), "x", ms=3, color=line.get_color(),
                             label=label(a) + " played back (stored)")
        axes[0].set_ylabel("ground receive - onboard time [s]")
        axes[0].set_title("Per packet: ground receive time minus onboard time")
        axes[0].legend(loc="best")
        # Age of the newest nav packet the ground holds: a sawtooth, exact at each arrival.
        rows = g.execute("SELECT ground_time_ns, onboard_time_ns FROM packets WHERE apid=? "
                         "ORDER BY ground_time_ns, onboard_time_ns", (nav_apid,)).fetchall()
        t_end = max(run.end_s(), rows[-1][0] / 1e9 if rows else 0)
        ts, ages, newest = [], [], None
        every = max(1, math.ceil(len(rows) / (MAX_POINTS // 2)))
        for k, (gt, ot) in enumerate(rows):
            gts = gt / 1e9
            if newest is not None and (k % every == 0 or k == len(rows) - 1):
                ts.append(gts)
                ages.append(gts - newest)
            newest = ot / 1e9 if newest is None else max(newest, ot / 1e9)
            if k % every == 0 or k == len(rows) - 1:
                ts.append(gts)
                ages.append(gts - newest)
        if newest is not None:
            ts.append(t_end)
            ages.append(t_end - newest)
        axes[1].plot(ts, ages, color=C_GROUND, lw=1,
                     label="age of the newest %s at the ground" % label(nav_apid))
        axes[1].set_ylabel("age [s]")
        axes[1].set_xlabel("ground receive time = simulated time [s]")
        axes[1].set_title("Staleness of the ground's navigation data versus truth (sim time)")
        axes[1].legend(loc="best")
        for ax in axes:
            shade(ax, self.any_silence(), "radio silence")
        fig.tight_layout()
        stats = g.execute("SELECT apid, COUNT(*), SUM(stored), MIN(ground_time_ns - "
                          "onboard_time_ns), AVG(ground_time_ns - onboard_time_ns), "
                          "MAX(ground_time_ns - onboard_time_ns) FROM packets GROUP BY apid "
                          "ORDER BY apid").fetchall()
        rows_html = "".join(
            "<tr><td>%s</td><td>%d</td><td>%d</td><td>%.3f</td><td>%.3f</td><td>%.3f</td></tr>"
            % (html.escape(label(a)), n, s or 0, lo / 1e9, mean / 1e9, hi / 1e9)
            for a, n, s, lo, mean, hi in stats)
        max_age = max(ages) if ages else 0.0
        self.section("staleness", "Telemetry staleness at the ground", self.save(
            fig, "staleness") + '<p>Largest age of the newest %s at the ground: '
            '<b data-max-age-s="%.6f">%.3f s</b>.</p>' % (html.escape(label(nav_apid)), max_age,
                                                           max_age) + '<table class="narrow"><tr><th>packet</th><th>received</th><th>'
            'played back</th><th>min delay [s]</th><th>mean delay [s]</th><th>max delay [s]</th>'
            '</tr>%s</table>' % rows_html)

    def events(self):
        run, s = self.run, self.run.summary
        ev = []  # (t_s or None, source, severity, text)
        ev.append((0.0, "orchestrator", "info", "run start (%s, %s pacing)" % (
            s.get("mode", "?"), s.get("pacing", "?"))))
        for c in s.get("commands") or []:
            ev.append((None, "operator", "info", "command: " + c))
        step_s = (s.get("step_ns") or 0) / 1e9
        for name, f in (s.get("federates") or {}).items():
            for k in f.get("dropped_at_steps") or []:
                ev.append((k * step_s, "orchestrator", "alarm", "%s dropped at step %d" % (name, k)))
            for k in f.get("rejoined_at_steps") or []:
                ev.append((k * step_s, "orchestrator", "info", "%s rejoined at step %d" % (name, k)))
            if f.get("error"):
                ev.append((None, "orchestrator", "alarm", "%s: %s" % (name, f["error"])))
        for d, wins in self.silence_windows().items():
            for a, b in wins:
                ev.append((a, "link (truth)", "warning", "%s radio silence begins" % d))
                ev.append((b, "link (truth)", "info", "%s radio silence ends" % d))
        if run.has("GuidanceStatus"):
            trans, _ = run.transitions("GuidanceStatus", "$.mode_name")
            for t, m in trans:
                ev.append((t, "guidance", "info", "mode %s" % m))
        end = s.get("sim_time_s")
        if s:
            ev.append((end, "orchestrator", "info" if s.get("outcome") == "finished" else "alarm",
                       "run %s%s" % (s.get("outcome", "?"),
                                     (": " + s["reason"]) if s.get("reason") else "")))
        n_ground = 0
        if run.ground:
            for t, kind, sev, src, msg in run.ground.execute(
                    "SELECT time_ns, kind, severity, source, message FROM events "
                    "ORDER BY time_ns, id"):
                ev.append((t / 1e9, "ground: " + src, sev, "%s: %s" % (kind, msg)))
                n_ground += 1
        ev.sort(key=lambda e: (e[0] if e[0] is not None else float("inf")))
        rows = "".join('<tr class="%s"><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>' % (
            html.escape(sev), "" if t is None else "%.3f" % t, html.escape(src), html.escape(sev),
            html.escape(text)) for t, src, sev, text in ev)
        note = ("%d ground events from ground.sqlite." % n_ground if run.ground else
                "No ground.sqlite: ground events absent; orchestrator, link and guidance events "
                "only.")
        self.section("events", "Events", '<p class="small">%s Link and guidance entries come '
                     'from recorded truth (LinkStats/RadioStatus silence, GuidanceStatus '
                     'mode_name).</p><table><tr><th>t [s]</th><th>source</th><th>severity</th>'
                     '<th>event</th></tr>%s</table>' % (html.escape(note), rows))

    def sources(self, truth, nav, ground_names):
        g = [n for n in ground_names if n]
        return '<p class="small">Truth: %s. Onboard: %s. Ground: %s.</p>' % (
            html.escape(truth if self.run.has("VehicleState") else "absent (no VehicleState)"),
            html.escape(nav if self.run.has("NavSolution") else "absent (no NavSolution)"),
            html.escape(", ".join(g) + " from ground.sqlite" if g else (
                "no matching parameters in ground.sqlite" if self.run.ground else
                "absent (no ground.sqlite)")))

    # -- page
    def write_html(self):
        s = self.run.summary
        title = "skyfed report: %s" % (s.get("scenario") or os.path.basename(self.run.dir))
        nav = " · ".join('<a href="#%s">%s</a>' % (sid, html.escape(t))
                         for sid, t, _, _ in self.sections)
        parts = []
        for sid, t, body, absent in self.sections:
            parts.append('<section id="%s" class="%s"><h2>%s</h2>%s</section>' % (
                sid, "absent" if absent else "present", html.escape(t), body))
        page = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>%s</title>
<link rel="icon" href="data:,">
<style>
body{font-family:sans-serif;margin:1.5em auto;max-width:1250px;color:#222;padding:0 1em}
h1{font-size:1.5em;margin-bottom:.2em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em}
nav{font-size:.9em;margin-bottom:1em}nav a{color:#0645ad;text-decoration:none}
img{max-width:100%%;height:auto;border:1px solid #ddd}
table{border-collapse:collapse;font-size:.85em;margin:.5em 0}
td,th{border:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}
table.kv th{background:#f4f4f4}.small{font-size:.85em;color:#555}
.note{color:#8a6d00;background:#fff8e1;padding:.4em;border-left:3px solid #e0b000}
.outcome{font-size:1.2em;font-weight:bold}.outcome.ok{color:#1a7f37}.outcome.bad{color:#b00020}
.row{display:flex;gap:2em;flex-wrap:wrap;align-items:flex-start}.row h3{margin-top:0}
tr.alarm td{background:#fde2e2}tr.warning td{background:#fff4d6}
</style></head><body>
<h1>%s</h1>
<p class="small">Run directory %s · generated %s UTC by tools/report/skyfed_report.py ·
truth = what the simulation computed (VehicleState, LinkStats); onboard = NavSolution;
ground = what the link delivered to the ground station (ground.sqlite).</p>
<nav>%s</nav>
%s
</body></html>
""" % (html.escape(title), html.escape(title), html.escape(self.run.dir),
            time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime()), nav, "\n".join(parts))
        path = os.path.join(self.out, "index.html")
        with open(path + ".tmp", "w") as f:
            f.write(page)
        os.replace(path + ".tmp", path)
        return path


SECTIONS = ("header", "position", "attitude", "speeds", "demands", "actuators", "track", "modes",
            "link", "staleness", "events")


def main(argv):
    ap = argparse.ArgumentParser(prog="skyfed report",
                                 description="HTML report and PNG plots of a skyfed run")
    ap.add_argument("run_dir", help="run directory made by `skyfed run SCENARIO --out DIR`")
    ap.add_argument("--out", help="output directory (default RUN_DIR/report)")
    args = ap.parse_args(argv)
    run_dir = os.path.abspath(args.run_dir)
    if not os.path.isdir(run_dir):
        print("skyfed report: %s: no such run directory" % args.run_dir, file=sys.stderr)
        return EXIT_BAD_INPUT
    if not os.path.isfile(os.path.join(run_dir, "run.sqlite")):
        print("skyfed report: %s: no run.sqlite (not a run directory of `skyfed run`, or the "
              "run has no recorder)" % args.run_dir, file=sys.stderr)
        return EXIT_BAD_INPUT
    out = os.path.abspath(args.out) if args.out else os.path.join(run_dir, "report")
    t0 = time.monotonic()
    try:
        run = RunData(run_dir)
    except sqlite3.DatabaseError as e:
        print("skyfed report: %s: %s" % (e.__class__.__name__, e), file=sys.stderr)
        print("skyfed report: %s/run.sqlite or ground.sqlite is not a readable run database"
              % args.run_dir, file=sys.stderr)
        return EXIT_BAD_INPUT
    os.makedirs(out, exist_ok=True)
    rep = Report(run, out)
    for name in SECTIONS:
        getattr(rep, name)()
    path = rep.write_html()
    print("report: %s (%d plots, %.1f s)" % (path, len(rep.pngs), time.monotonic() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
