// Browser test of the ground federate in a realtime federation run (issue 8; docs/ground.md "The
// federate"): writes a scenario (link with a scheduled radio silence, guidance, ground, recorder
// and the onboard side), runs `skyfed run`, reads the URL and token the ground printed, opens the
// page in headless Debian Chromium (playwright-core) and checks: plots advance, the silence shows
// LOS then AOS, hold_here sent from the page is accepted and guidance/mode = hold (3) arrives in
// telemetry; saves a screenshot. --vehicle real: the SPRITE vehicle federate's onboard telemetry;
// --vehicle standin: telemetry_source + guidance_point_mass (needs only skyfed-testfed).
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync, mkdirSync, writeFileSync, readFileSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const { chromium } = require("playwright-core");

const arg = (name, fallback) => {
  const i = process.argv.indexOf("--" + name);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const skyfed = arg("skyfed");
const root = arg("root", process.cwd());
const chromiumPath = arg("chromium", "/usr/bin/chromium");
const screenshot = arg("screenshot", "");
const vehicleKind = arg("vehicle", "standin");
const domain = arg("domain", "169");
const results = [];
const check = (name, ok, detail = "") => {
  results.push({ name, ok });
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ": " + detail : ""}`);
};
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const kHoldMode = 3;  // federates/guidance/types.h Mode::hold

// The silence [14 s, 18 s) both ways; LOS is declared 2 s after the last frame (los_timeout).
function scenarioText() {
  const onboard = vehicleKind === "real"
    ? { federates: "  vehicle/sprite-1: {period: 1}\n  environment: {period: 1}\n",
        vehicle: `    model: ${root}/deploy/vehicles/sprite.yaml\n`,
        extra: "environment:\n  atmosphere: {model: isa1976}\n  wind: {steady_ned_mps: [2, 0, 0]}\n",
        down_m: -10 }  // SPRITE starts in the hover at 10 m (as deploy/scenarios/default.yaml)
    : { federates: "  telemetry_source/sprite-1: {period: 1}\n  guidance_point_mass/sprite-1: {period: 1}\n",
        vehicle: "", extra: "", down_m: 0 };
  return `name: ground-e2e
seed: 8
federation:
  domain: ${domain}
  step: 10ms
  duration: 40s
  pacing: realtime
  join_timeout: 30s
federates:
${onboard.federates}  guidance/sprite-1: {period: 1}
  link: {period: 1}
  ground: {period: 1}
  recorder: {period: 1}
vehicles:
  sprite-1:
${onboard.vehicle}    initial: {position_ned_m: [0, 0, ${onboard.down_m}], attitude_deg: [0, 0, 0], velocity_body_mps: [0, 0, 0]}
telemetry:
  dictionary: ${root}/deploy/telemetry/sprite.yaml
  key_file: ${root}/deploy/keys/demo.key
link:
  downlink: {rate_bps: 19200, overhead_bytes: 12, latency: 2ms}
  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 2ms}
  silence: [{from: 14s, for: 4s, direction: both}]
guidance:
  plan: plan.yaml
  lost_link: {enabled: false}
ground:
  http: 127.0.0.1:0
  plots: [body/altitude_m, guidance/mode, body/phi_rad]
${onboard.extra}`;
}

const kPlan = `mission:
  home: {north_m: 0, east_m: 0, ground_altitude_m: 0, return_altitude_m: 10}
  takeoff: {altitude_m: 10, at: 0s}
  speed_mps: 3
  acceptance_radius_m: 3
  turn: fly_over
  waypoints:
    - {north_m: 60, east_m: 0}
    - {north_m: 60, east_m: 60}
  finish: hold
`;

async function waitForUrl(runDir, child) {
  const out = join(runDir, "logs", "ground.out");
  for (let i = 0; i < 300; i++) {
    if (child.exitCode !== null) throw new Error("skyfed run exited early with " + child.exitCode);
    if (existsSync(out)) {
      const m = readFileSync(out, "utf8").match(/open (\S+)  command token ([0-9a-f]+)/);
      if (m) return { url: m[1], token: m[2] };
    }
    await sleep(100);
  }
  throw new Error("the ground printed no url in 30 s (" + out + ")");
}

const work = mkdtempSync(join(tmpdir(), "skyfed-e2e-fed-"));
const userDir = join(work, "profile");
mkdirSync(userDir);
let run, context;
const t_start = Date.now();
try {
  writeFileSync(join(work, "plan.yaml"), kPlan);
  writeFileSync(join(work, "scenario.yaml"), scenarioText());
  const runDir = join(work, "run");
  run = spawn(skyfed, ["run", join(work, "scenario.yaml"), "--out", runDir, "--quiet"],
              { stdio: ["ignore", "inherit", "inherit"] });
  const ground = await waitForUrl(runDir, run);
  check("ground printed url and token", true, ground.url);
  context = await chromium.launchPersistentContext(userDir, {
    executablePath: chromiumPath,
    headless: true,
    viewport: { width: 1400, height: 1500 },
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run"],
  });
  const page = context.pages()[0] || (await context.newPage());
  const consoleErrors = [];
  page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
  page.on("pageerror", (e) => consoleErrors.push(String(e)));
  await page.goto(ground.url);
  const param = (n) => page.evaluate((name) => {
    for (const r of document.querySelectorAll("#parameters tbody tr")) {
      const c = r.querySelectorAll("td");
      if (c[0] && c[0].textContent === name) return Number(c[1].textContent);
    }
    return null;
  }, n);

  // 1. Plots advance.
  const plotted = "body/altitude_m";
  await page.waitForFunction((n) => window.skyfed && window.skyfed.plotPoints(n) > 3, plotted, { timeout: 20000 });
  const t0 = await page.evaluate((n) => window.skyfed.plotLastT(n), plotted);
  await page.waitForFunction(([n, t]) => window.skyfed.plotLastT(n) > t + 1.0, [plotted, t0], { timeout: 15000 });
  const t1 = await page.evaluate((n) => window.skyfed.plotLastT(n), plotted);
  check("plot of " + plotted + " advances", t1 > t0 + 1.0, `last sample ${t0.toFixed(1)} s -> ${t1.toFixed(1)} s`);

  // 2. The scheduled silence: LOS, then AOS.
  await page.waitForFunction(() => document.getElementById("link-state").textContent === "LOS", null, { timeout: 25000 });
  const tLos = await page.evaluate((n) => window.skyfed.plotLastT(n), plotted);
  check("LOS shown during the radio silence", true, `last sample before it ${tLos.toFixed(2)} s`);
  await page.waitForFunction(() => document.getElementById("link-state").textContent === "AOS", null, { timeout: 15000 });
  check("AOS shown after the silence", true);

  // 3. hold_here from the page; accepted by the echo; guidance/mode = hold in telemetry.
  const modeBefore = await param("guidance/mode");
  await page.selectOption("#command-name", "hold_here");
  await page.fill("#token", ground.token);
  await page.click("#command-send");
  await page.waitForFunction(() => /queued as #/.test(document.getElementById("command-result").textContent), null, { timeout: 10000 });
  await page.waitForFunction(() => [...document.querySelectorAll("#command-history tbody tr")]
    .some((r) => /hold_here/.test(r.innerText) && /accepted/.test(r.innerText)), null, { timeout: 15000 });
  check("hold_here in the command history, accepted by the echo", true);
  let mode = null;
  for (let i = 0; i < 50 && mode !== kHoldMode; i++) { await sleep(200); mode = await param("guidance/mode"); }
  check("guidance/mode = hold arrives in telemetry", mode === kHoldMode, `mode ${modeBefore} -> ${mode}`);
  check("instructor view labelled TRUTH (instructor)",
        /TRUTH \(instructor\)/.test(await page.locator("#panel-truth").innerText()));
  if (screenshot) {
    mkdirSync(dirname(screenshot), { recursive: true });
    await page.screenshot({ path: screenshot, fullPage: true });
    console.log("screenshot: " + screenshot);
  }
  check("no console errors", consoleErrors.length === 0, consoleErrors.join(" | "));
  // 4. The run ends by itself with its summary.
  for (let i = 0; i < 400 && run.exitCode === null; i++) await sleep(100);
  check("skyfed run finished with status 0", run.exitCode === 0, String(run.exitCode));
  const s = JSON.parse(readFileSync(join(runDir, "summary.json"), "utf8"));
  const g = s.federates.ground.stats;
  check("ground counted one LOS and the operator command", g.los_count === 1 && g.commands.commands_accepted === 1,
        `los ${g.los_count}, accepted ${g.commands.commands_accepted}, archived ${g.packets_archived}`);
} catch (e) {
  check("browser test ran to the end", false, e.message);
} finally {
  if (context) await context.close().catch(() => {});
  if (run && run.exitCode === null) run.kill("SIGINT");
  if (!process.env.SKYFED_KEEP_TEST_DIRS) rmSync(work, { recursive: true, force: true });
}
const failed = results.filter((r) => !r.ok).length;
console.log(`e2e: ${results.length - failed} passed, ${failed} failed (${((Date.now() - t_start) / 1000).toFixed(1)} s)`);
process.exit(failed ? 1 : 0);
