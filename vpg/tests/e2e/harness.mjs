// Shared pieces of the browser tests: the server (python -m vpg, as ./scripts/vpg starts it), Debian's Chromium
// through playwright-core, console-error capture, direct fmpy answers (reference.py) and the output folder.
import { spawn, spawnSync } from "node:child_process";
import { mkdirSync, mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { createRequire } from "node:module";

const here = dirname(fileURLToPath(import.meta.url));
export const ROOT = resolve(here, "..", "..", "..");
const require = createRequire(join(ROOT, "vpg", "web", "package.json"));
const { chromium } = require("playwright-core");

export const OUT = process.env.VPG_TEST_OUTPUT || join(ROOT, "build", "vpg-e2e");
mkdirSync(OUT, { recursive: true });
const PYTHON = join(ROOT, ".venv", "bin", "python");
const FMU = process.env.VEHICLE_RIDE_FMU || join(ROOT, "build", "VehicleRide.fmu");

// A server with a run library of its own (never the user's), kept across restarts when the same `data` is given.
export function startServer(data = mkdtempSync(join(tmpdir(), "vpg-e2e-data-")), args = []) {
  return new Promise((ok, fail) => {
    const proc = spawn(PYTHON, ["-m", "vpg", "--port", "0", "--fmu", FMU, "--data", data, ...args], {
      cwd: ROOT, env: { ...process.env, PYTHONPATH: ROOT }, stdio: ["ignore", "pipe", "pipe"],
    });
    let out = "";
    proc.stdout.on("data", (b) => {
      out += b;
      const m = out.match(/http:\/\/[\d.]+:\d+\//);
      if (m) ok({ url: m[0], data, stop: () => proc.kill("SIGTERM") });
    });
    proc.stderr.on("data", (b) => process.stderr.write(b));
    proc.on("exit", (code) => fail(new Error(`server exited (${code}): ${out}`)));
  });
}

// The flags this machine's Chromium needs headless (closed network, no GPU); playwright adds a fresh profile.
export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
  });
}

// A page that records every console error and page error; `errors` must stay empty.
export async function openPage(browser, url) {
  const context = await browser.newContext({ viewport: { width: 1500, height: 900 }, acceptDownloads: true });
  const page = await context.newPage();
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(`console: ${m.text()}`); });
  page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
  page.on("requestfailed", (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(url);
  await page.waitForFunction(() => document.querySelector("#status")?.textContent.includes("press Drive"));
  return { page, context, errors };
}

export function reference(request) {
  const r = spawnSync(PYTHON, [join(ROOT, "vpg", "tests", "reference.py")], {
    input: JSON.stringify(request), encoding: "utf8", env: { ...process.env, VEHICLE_RIDE_FMU: FMU },
  });
  if (r.status !== 0) throw new Error(`reference.py failed: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

export async function setField(page, name, value) {
  const el = page.locator(`[data-name="${name}"]`);
  if ((await el.evaluate((e) => e.tagName)) === "SELECT") await el.selectOption(String(value));
  else await el.fill(String(value));
}

export async function driveAndWait(page, timeout = 120000) {
  const before = await page.evaluate(() => window.__vpg.state.runs.length);
  await page.click("#drive");
  await page.waitForFunction((n) => {
    const s = window.__vpg.state;
    return s.runs.length > n ? s.runs[s.runs.length - 1].status !== "running" && s.runs[s.runs.length - 1].status !== "waiting"
      : s.nextId > n + 1 && !s.current;
  }, before, { timeout });
  return page.evaluate(() => {
    const r = window.__vpg.state.selected;
    return r && { id: r.id, status: r.status, n: r.n, startValues: r.startValues, stopTime: r.stopTime, h: r.h };
  });
}
