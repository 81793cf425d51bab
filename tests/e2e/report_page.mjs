// Browser test of the run report (issue 9 item 3; docs/report.md): opens RUN_DIR/report/index.html
// from file:// in headless Debian Chromium via playwright-core (fresh profile, no network) and
// checks: every section is there, every embedded plot decoded to a real image, no request left
// the page, no console errors; saves a screenshot. Args: --report FILE --chromium PATH
// [--screenshot PNG] [--sections a,b,...] (sections that must hold a plot).
import { mkdtempSync, rmSync, mkdirSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const { chromium } = require("playwright-core");

const arg = (name, fallback) => {
  const i = process.argv.indexOf("--" + name);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const reportPath = resolve(arg("report", ""));
const chromiumPath = arg("chromium", "/usr/bin/chromium");
const screenshot = arg("screenshot", "");
const withPlots = arg("sections", "position,attitude,speeds,demands,track,modes,link").split(",");
const allSections = ["header", "position", "attitude", "speeds", "demands", "actuators", "track",
                     "modes", "link", "staleness", "events"];
const results = [];
const check = (name, ok, detail = "") => {
  results.push({ name, ok });
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ": " + detail : ""}`);
};

const userDir = mkdtempSync(join(tmpdir(), "skyfed-e2e-report-"));
let context;
try {
  if (!existsSync(reportPath)) throw new Error("no report at " + reportPath);
  context = await chromium.launchPersistentContext(userDir, {
    executablePath: chromiumPath,
    headless: true,
    viewport: { width: 1300, height: 1400 },
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run"],
  });
  const page = context.pages()[0] || (await context.newPage());
  const consoleErrors = [];
  const external = [];
  page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
  page.on("pageerror", (e) => consoleErrors.push(String(e)));
  page.on("requestfailed", (r) => consoleErrors.push("request failed: " + r.url()));
  page.on("request", (r) => {
    const u = r.url();
    if (!u.startsWith("file:") && !u.startsWith("data:")) external.push(u);
  });
  await page.goto(pathToFileURL(reportPath).href, { waitUntil: "load" });

  const found = await page.$$eval("section", (s) => s.map((e) => [e.id, e.className]));
  const ids = found.map(([id]) => id);
  check("every section present, in order", JSON.stringify(ids) === JSON.stringify(allSections),
        ids.join(","));
  for (const sid of withPlots) {
    const cls = (found.find(([id]) => id === sid) || [])[1];
    check(`section ${sid} holds a plot`, cls === "present", cls || "missing");
  }
  const images = await page.$$eval("img", (imgs) =>
    imgs.map((i) => ({ alt: i.alt, ok: i.complete && i.naturalWidth > 0, w: i.naturalWidth,
                       h: i.naturalHeight })));
  check("plots embedded", images.length >= withPlots.length, `${images.length} images`);
  const broken = images.filter((i) => !i.ok || i.w < 700 || i.h < 450);
  check("every plot decoded by the browser (>= 700 x 450 px)", broken.length === 0,
        broken.map((i) => `${i.alt} ${i.w}x${i.h}`).join(", "));
  const outcome = await page.locator("#header .outcome").innerText();
  check("header shows the outcome", outcome.length > 0, outcome);
  const events = await page.locator("#events tr").count();
  check("event list has rows", events > 1, `${events - 1} events`);
  check("no request left the page (self-contained)", external.length === 0, external.join(", "));

  if (screenshot) {
    mkdirSync(dirname(screenshot), { recursive: true });
    // The header and the first plots: what a reader sees on opening the report.
    await page.screenshot({ path: screenshot, fullPage: false });
    console.log("screenshot: " + screenshot);
  }
  check("no console errors", consoleErrors.length === 0, consoleErrors.join(" | "));
} catch (e) {
  check("browser test ran to the end", false, e.message);
} finally {
  if (context) await context.close().catch(() => {});
  rmSync(userDir, { recursive: true, force: true });
}
const failed = results.filter((r) => !r.ok).length;
console.log(`e2e: ${results.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
