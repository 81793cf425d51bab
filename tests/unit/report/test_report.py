#!/usr/bin/python3
# Tests of `skyfed report` (issue 9 item 3; docs/report.md): real in-process runs of small
# scenarios, then the report: sections present or noted absent, PNGs valid, header numbers equal
# to summary.json, silence windows and link totals as the scenario made them, staleness of the
# ground's nav data across a silence, bad run directories rejected with exit 2.
# Environment: SKYFED_BIN (skyfed), SKYFED_SOURCE_DIR, SKYFED_GROUND_DEMO (optional).
import base64
import html
import json
import os
import re
import shutil
import sqlite3
import struct
import subprocess
import sys
import tempfile
import unittest

SRC = os.environ.get("SKYFED_SOURCE_DIR", os.path.abspath(os.path.join(
    os.path.dirname(__file__), "../../..")))
SKYFED = os.environ.get("SKYFED_BIN", os.path.join(SRC, "build/bin/skyfed"))
GROUND_DEMO = os.environ.get("SKYFED_GROUND_DEMO", "")
SECTIONS = ("header", "position", "attitude", "speeds", "demands", "actuators", "track", "modes",
            "link", "staleness", "events")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

PLAN = """mission:
  home: {north_m: 0, east_m: 0, ground_altitude_m: 0, return_altitude_m: 10}
  takeoff: {altitude_m: 10, at: 0s}
  speed_mps: 5
  acceptance_radius_m: 3
  turn: fly_over
  waypoints:
    - {north_m: 40, east_m: 0}
    - {north_m: 40, east_m: 60}
  finish: hold
"""

# The SPRITE vehicle, environment and recorder for 5 s (DDS domain 175; in-process uses none).
VEHICLE = """name: report-vehicle
seed: 7
federation: {domain: 175, step: 10ms, duration: 5s, pacing: afap}
federates:
  vehicle/sprite-1: {period: 1}
  environment: {period: 1}
  recorder: {period: 1}
vehicles:
  sprite-1:
    model: @SRC@/deploy/vehicles/sprite.yaml
    initial: {position_ned_m: [0, 0, -10], attitude_deg: [0, 0, 0], velocity_body_mps: [0, 0, 0]}
environment:
  atmosphere: {model: isa1976}
  wind: {steady_ned_mps: [5, 0, 0]}
  turbulence: {model: dryden, intensity: light, span_m: 1.6}
"""

# Guidance on the point-mass stand-in with the scripted uplink, the link with a scheduled 8 s
# silence of both directions at 10 s, and a 100 B/100 ms downlink flow (8 kbit/s at 19.2 kbit/s).
POINT_MASS = """name: report-point-mass
seed: 5
federation: {domain: 176, step: 100ms, duration: 40s, pacing: afap, join_timeout: 30s}
federates:
  guidance/sprite-1: {period: 1}
  guidance_point_mass/sprite-1: {period: 1}
  guidance_uplink_stub/sprite-1: {period: 1}
  link: {period: 1}
  radio_source: {period: 1}
  recorder: {period: 1}
vehicles:
  sprite-1: {initial: {position_ned_m: [0, 0, 0]}}
telemetry:
  dictionary: @SRC@/deploy/telemetry/sprite.yaml
  key_file: @SRC@/deploy/keys/demo.key
guidance:
  plan: plan.yaml
  lost_link: {enabled: true, timeout: 5s, hold: 10s}
link:
  downlink: {rate_bps: 19200, overhead_bytes: 12, latency: 2ms, queue_bytes: 16384}
  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 2ms}
  silence: [{from: 10s, for: 8s, direction: both}]
testing:
  guidance_uplink_stub/sprite-1:
    commands:
      - {at: 2050ms, command: heartbeat}
      - {at: 4050ms, command: heartbeat}
  radio_source:
    flows:
      - {vehicle: sprite-1, direction: downlink, bytes: 100, period: 100ms, start: 60ms}
"""

# SPRITE flown by guidance in wind and turbulence, the link with a 6 s silence at 8 s and a
# downlink flow: every vehicle-side section at once (the browser test's page).
MISSION = """name: report-mission
seed: 9
federation: {domain: 177, step: 10ms, duration: 20s, pacing: afap, join_timeout: 30s}
federates:
  vehicle/sprite-1: {period: 1}
  environment: {period: 1}
  guidance/sprite-1: {period: 1}
  link: {period: 1}
  radio_source: {period: 1}
  recorder: {period: 1}
vehicles:
  sprite-1:
    model: @SRC@/deploy/vehicles/sprite.yaml
    initial: {position_ned_m: [0, 0, 0], attitude_deg: [0, 0, 0], velocity_body_mps: [0, 0, 0]}
environment:
  atmosphere: {model: isa1976}
  wind: {steady_ned_mps: [3, 0, 0]}
  turbulence: {model: dryden, intensity: light, span_m: 1.6}
telemetry:
  dictionary: @SRC@/deploy/telemetry/sprite.yaml
  key_file: @SRC@/deploy/keys/demo.key
guidance:
  plan: plan.yaml
  lost_link: {enabled: false}
link:
  downlink: {rate_bps: 19200, overhead_bytes: 12, latency: 2ms, queue_bytes: 16384}
  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 2ms}
  silence: [{from: 8s, for: 6s, direction: both}]
testing:
  radio_source:
    flows:
      - {vehicle: sprite-1, direction: downlink, bytes: 100, period: 100ms, start: 60ms}
"""

# The mission with the ground federate instead of the test flow: the vehicle's telemetry goes
# through the link to the ground, which archives it in RUN_DIR/ground.sqlite; 6 s silence at 8 s.
GROUND = MISSION.replace("name: report-mission", "name: report-ground").replace(
    "domain: 177", "domain: 178").replace("duration: 20s", "duration: 30s").replace(
    "  radio_source: {period: 1}\n", "  ground/sprite-1: {period: 1}\n").replace(
    """testing:
  radio_source:
    flows:
      - {vehicle: sprite-1, direction: downlink, bytes: 100, period: 100ms, start: 60ms}
""", "ground:\n  archive_batch_packets: 50\n")

SCENARIOS = {"vehicle": VEHICLE, "point_mass": POINT_MASS, "mission": MISSION, "ground": GROUND}


def make_run(name, run_dir):
    """Writes scenario `name` (and the plan) next to `run_dir` and runs it in-process."""
    base = os.path.dirname(os.path.abspath(run_dir))
    os.makedirs(base, exist_ok=True)
    with open(os.path.join(base, "plan.yaml"), "w") as f:
        f.write(PLAN)
    path = os.path.join(base, name + ".yaml")
    with open(path, "w") as f:
        f.write(SCENARIOS[name].replace("@SRC@", SRC))
    p = subprocess.run([SKYFED, "run", path, "--out", run_dir, "--in-process", "--quiet"],
                       capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        raise RuntimeError("skyfed run %s failed (%d): %s" % (name, p.returncode, p.stderr))
    return run_dir


def report(run_dir, *extra):
    return subprocess.run([SKYFED, "report", run_dir] + list(extra), capture_output=True,
                          text=True, timeout=300)


def png_size(data):
    """(width, height) from the IHDR chunk; asserts the signature and chunk order."""
    assert data[:8] == PNG_SIGNATURE, "not a PNG signature"
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR" and length == 13, "first chunk is not IHDR"
    return struct.unpack(">II", data[16:24])


def sections(page):
    """{id: 'present' | 'absent'} of the page's <section> elements, and their bodies."""
    out = {}
    for m in re.finditer(r'<section id="(\w+)" class="(present|absent)">(.*?)</section>', page,
                         re.S):
        out[m.group(1)] = (m.group(2), m.group(3))
    return out


class ReportCase(unittest.TestCase):
    scenario = None
    run_dir = None
    result = None
    tmp = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="skyfed-report-")
        cls.run_dir = make_run(cls.scenario, os.path.join(cls.tmp, cls.scenario))
        cls.prepare()
        cls.result = report(cls.run_dir)
        cls.out = os.path.join(cls.run_dir, "report")
        with open(os.path.join(cls.run_dir, "summary.json")) as f:
            cls.summary = json.load(f)
        cls.page = ""
        if os.path.exists(os.path.join(cls.out, "index.html")):
            with open(os.path.join(cls.out, "index.html")) as f:
                cls.page = f.read()
        cls.sections = sections(cls.page)

    @classmethod
    def prepare(cls):
        pass

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def db(self):
        return sqlite3.connect(os.path.join(self.run_dir, "run.sqlite"))

    def check_report_written(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        index = os.path.join(self.out, "index.html")
        self.assertIn("report: " + index, self.result.stdout)
        self.assertTrue(os.path.isfile(index))

    def check_sections(self, present):
        self.assertEqual(sorted(self.sections), sorted(SECTIONS))
        for sid in SECTIONS:
            want = "present" if sid in present else "absent"
            self.assertEqual(self.sections[sid][0], want, sid)

    def check_pngs(self, names):
        """Every PNG written is a valid, sizeable image, embedded byte for byte in the page."""
        written = sorted(f[:-4] for f in os.listdir(self.out) if f.endswith(".png"))
        self.assertEqual(written, sorted(names))
        embedded = re.findall(r'<img alt="(\w+)" src="data:image/png;base64,([^"]+)"', self.page)
        self.assertEqual(sorted(n for n, _ in embedded), sorted(names))
        for name, b64 in embedded:
            with open(os.path.join(self.out, name + ".png"), "rb") as f:
                data = f.read()
            self.assertEqual(base64.b64decode(b64), data, name)
            w, h = png_size(data)
            # The figures are 8-12 in wide and 5-9 in tall at 100 dpi.
            self.assertGreaterEqual(w, 700, name)
            self.assertGreaterEqual(h, 450, name)
            # A plot with data lines and labels compresses to well over 20 kB; an empty
            # figure of that size to under 10 kB.
            self.assertGreater(len(data), 20000, name)

    def check_played_back_count(self):
        """The staleness table's played-back column sums to the archive's stored packets."""
        g = sqlite3.connect(os.path.join(self.run_dir, "ground.sqlite"))
        stored = g.execute("SELECT COUNT(*) FROM packets WHERE stored=1").fetchone()[0]
        self.assertGreater(stored, 0)
        cells = re.findall(r"<tr><td>[^<]+</td><td>(\d+)</td><td>(\d+)</td>",
                           self.sections["staleness"][1])
        self.assertEqual(sum(int(s) for _, s in cells), stored)

    def check_header(self):
        cells = {k: (v, text) for k, v, text in re.findall(
            r'<td data-summary="([\w.]+)" data-value="([^"]*)">([^<]*)</td>', self.page)}
        for key in ("scenario", "seed", "outcome", "mode", "pacing", "sim_time_s",
                    "steps_completed", "steps_total", "step_ns", "wall_time_s",
                    "speed_vs_realtime", "overruns.count", "digest"):
            value = self.summary
            for part in key.split("."):
                value = value[part]
            self.assertIn(key, cells)
            exact, text = cells[key]
            self.assertEqual(json.loads(html.unescape(exact)), value, key)
            if isinstance(value, float):  # shown to 6 significant digits
                self.assertAlmostEqual(float(text), value, delta=abs(value) * 1e-5, msg=key)
            else:
                self.assertEqual(text, str(value), key)
        digests = dict(re.findall(r'<td data-federate-digest="([^"]+)">([0-9a-f]+)</td>',
                                  self.page))
        self.assertEqual(digests, {n: f["digest"] for n, f in self.summary["federates"].items()})


class ReportVehicleRun(ReportCase):
    scenario = "vehicle"

    def test_report_has_the_vehicle_sections_and_notes_the_absent_topics(self):
        self.check_report_written()
        self.check_sections({"header", "position", "attitude", "speeds", "track", "events"})
        body = dict((k, v[1]) for k, v in self.sections.items())
        self.assertIn("No GuidanceDemand topic", body["demands"])
        self.assertIn("No GuidanceStatus topic", body["modes"])
        self.assertIn("No LinkStats or RadioStatus topic", body["link"])
        self.assertIn("No ground.sqlite", body["staleness"])
        self.assertIn("VehicleState carries no rotor fields", body["actuators"])

    def test_pngs_are_valid_and_embedded(self):
        self.check_pngs(["position", "attitude", "speeds", "track"])

    def test_header_numbers_equal_summary_json(self):
        self.check_header()
        self.assertEqual(self.summary["steps_completed"], 500)

    def test_out_option_writes_elsewhere(self):
        other = os.path.join(self.tmp, "elsewhere")
        r = report(self.run_dir, "--out", other)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.isfile(os.path.join(other, "index.html")))
        self.assertTrue(os.path.isfile(os.path.join(other, "track.png")))


class ReportPointMassLink(ReportCase):
    scenario = "point_mass"

    def test_report_has_guidance_and_link_sections(self):
        self.check_report_written()
        self.check_sections({"header", "position", "attitude", "speeds", "demands", "track",
                             "modes", "link", "events"})
        self.check_pngs(["position", "attitude", "speeds", "demands", "track", "modes", "link"])
        self.check_header()

    def test_silence_windows_are_the_scheduled_ones(self):
        # Scenario: silence [10 s, 18 s) both directions. LinkStats is valid at the end of each
        # 100 ms step, so the first silent sample is at 10.0 or 10.1 s and the first clear one
        # at 18.0 or 18.1 s: one step of tolerance.
        rows = re.findall(r"<tr><td>(downlink|uplink)</td><td>([\d.]+)</td><td>([\d.]+)</td>"
                          r"<td>([\d.]+)</td></tr>", self.sections["link"][1])
        self.assertEqual(sorted(r[0] for r in rows), ["downlink", "uplink"])
        for _, a, b, length in rows:
            self.assertAlmostEqual(float(a), 10.0, delta=0.1 + 1e-9)
            self.assertAlmostEqual(float(b), 18.0, delta=0.1 + 1e-9)
            self.assertAlmostEqual(float(length), 8.0, delta=1e-9 + 0.1)

    def test_link_totals_equal_the_link_federates_statistics(self):
        stats = self.summary["federates"]["link"]["stats"]["vehicles"]["sprite-1"]
        rows = re.findall(r"<tr><td>(downlink|uplink)</td><td>(\d+)</td><td>(\d+)</td>",
                          self.sections["link"][1])
        self.assertEqual(len(rows), 2)
        for d, offered, delivered in rows:
            self.assertEqual(int(offered), stats[d]["offered_frames"], d)
            self.assertEqual(int(delivered), stats[d]["delivered_frames"], d)
        # 100 B every 100 ms from 60 ms over 40 s: 399 frames offered on the downlink, and the
        # 16 kB queue holds the 8 s backlog (80 frames, 8 kB), so all are delivered.
        self.assertEqual(stats["downlink"]["offered_frames"], 399)
        self.assertEqual(stats["downlink"]["delivered_frames"], 399)

    def test_mode_timeline_lists_every_mode_change(self):
        rows = re.findall(r"<tr><td>([\d.]+)</td><td>(\w+)</td></tr>", self.sections["modes"][1])
        con = self.db()
        changes = con.execute(
            "SELECT COUNT(*) FROM (SELECT json_extract(json,'$.mode_name') v, LAG(json_extract("
            "json,'$.mode_name')) OVER (ORDER BY valid_ns) p FROM samples WHERE "
            "topic='GuidanceStatus') WHERE p IS NULL OR v != p").fetchone()[0]
        self.assertEqual(len(rows), changes)
        self.assertEqual(rows[0][1], "idle")
        # Lost link (timeout 5 s after the heartbeat accepted near 4 s) comes during the run.
        self.assertIn("lost_link", [m for _, m in rows])

    def test_ground_sections_absent_without_ground_archive(self):
        self.assertIn("No ground.sqlite", self.sections["staleness"][1])


@unittest.skipUnless(GROUND_DEMO and os.access(GROUND_DEMO, os.X_OK), "no ground_web_demo")
class ReportGroundArchive(ReportCase):
    """The point-mass run with a ground archive written by ground_web_demo (the ground station
    core with its synthetic vehicle: nav at 10 Hz, a silence [20 s, 30 s), played back after)."""
    scenario = "point_mass"

    @classmethod
    def prepare(cls):
        subprocess.run([GROUND_DEMO, "--http", "127.0.0.1:0", "--archive",
                        os.path.join(cls.run_dir, "ground.sqlite"), "--duration", "40s",
                        "--speed", "100", "--los-at", "20s", "--los-for", "10s"],
                       check=True, capture_output=True, timeout=120)

    def test_staleness_and_ground_events_present(self):
        self.check_report_written()
        self.assertEqual(self.sections["staleness"][0], "present")
        self.assertIn("staleness", [f[:-4] for f in os.listdir(self.out) if f.endswith(".png")])
        self.assertIn("ground events from ground.sqlite", self.sections["events"][1])
        self.assertIn("LOS: no frame for 1s", self.sections["events"][1])

    def test_max_nav_age_is_the_silence_length(self):
        # The newest nav packet the ground holds ages through the 10 s silence, then playback
        # and live packets bring it back: its maximum is 10 s plus at most one 100 ms period.
        m = re.search(r'data-max-age-s="([\d.]+)"', self.sections["staleness"][1])
        self.assertIsNotNone(m)
        self.assertGreaterEqual(float(m.group(1)), 10.0 - 1e-9)
        self.assertLessEqual(float(m.group(1)), 10.1 + 1e-9)

    def test_played_back_packets_counted(self):
        self.check_played_back_count()


@unittest.skipUnless(os.environ.get("SKYFED_HAVE_GROUND") == "1", "no ground federate in skyfed")
class ReportGroundFederate(ReportCase):
    """SPRITE, guidance, link and the ground federate: every section from real data."""
    scenario = "ground"

    def test_every_section_present_with_its_plot(self):
        self.check_report_written()
        self.check_sections(set(SECTIONS))
        self.check_pngs(["position", "attitude", "speeds", "demands", "actuators", "track",
                         "modes", "link", "staleness"])
        self.check_header()

    def test_actuators_are_the_received_servo_voltages(self):
        body = self.sections["actuators"][1]
        for axis in ("roll", "pitch", "heading", "altitude"):
            self.assertIn("fcs/%s/servo_v" % axis, body)

    def test_max_nav_age_is_the_silence_plus_at_most_two_nav_periods(self):
        # Silence [8 s, 14 s): the last nav packet before it was sampled at most one 100 ms
        # period before 8 s, the first fresh one after it at most one period after 14 s (the
        # onboard side sends live packets before playback), plus its time on air (< 50 ms at
        # 19.2 kbit/s) and one 10 ms step: 6.0 s to 6.25 s.
        m = re.search(r'data-max-age-s="([\d.]+)"', self.sections["staleness"][1])
        self.assertIsNotNone(m)
        self.assertGreaterEqual(float(m.group(1)), 6.0)
        self.assertLessEqual(float(m.group(1)), 6.25)

    def test_stored_packets_and_los_reported(self):
        self.check_played_back_count()
        self.assertIn("nav (apid 0x010)", self.sections["staleness"][1])
        self.assertIn("LOS", self.sections["events"][1])


class ReportBadRunDir(unittest.TestCase):
    def test_missing_directory_exits_2(self):
        r = report("/nonexistent/skyfed-run")
        self.assertEqual(r.returncode, 2)
        self.assertIn("no such run directory", r.stderr)

    def test_directory_without_run_sqlite_exits_2(self):
        with tempfile.TemporaryDirectory() as d:
            r = report(d)
            self.assertEqual(r.returncode, 2)
            self.assertIn("no run.sqlite", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "report")))

    def test_corrupt_run_sqlite_exits_2(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "run.sqlite"), "w") as f:
                f.write("not a database")
            r = report(d)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("run.sqlite", r.stderr)


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "make-run":  # for the browser test
        print(make_run(sys.argv[2], sys.argv[3]))
        sys.exit(0)
    unittest.main()
