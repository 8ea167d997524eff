// Browser end-to-end tests of the virtual proving ground: headless Debian Chromium driven by playwright-core
// against a real server on 127.0.0.1. Screenshots go to build/vpg-e2e/ (VPG_TEST_OUTPUT). Any console error fails.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { startServer, launch, openPage, reference, setField, driveAndWait, OUT } from "./harness.mjs";

let server, browser, model;
before(async () => {
  server = await startServer();
  browser = await launch();
  model = await (await fetch(server.url + "api/model")).json();
});
after(async () => {
  await browser?.close();
  server?.stop();
});

const shot = (page, name, selector) => (selector ? page.locator(selector) : page).screenshot({ path: join(OUT, name) });

test("Drive: speed and road class from the form, the verdict is the FMU's, the scene animates", async () => {
  const { page, context, errors } = await openPage(browser, server.url);
  await setField(page, "vehicle.speed", 80);
  await setField(page, "road.class", 4);
  await page.fill("#stopTime", "120");
  const run = await driveAndWait(page);
  assert.equal(run.status, "completed");
  assert.equal(run.startValues["vehicle.speed"], 80 / 3.6);
  assert.equal(run.startValues["road.class"], 4);
  await page.waitForSelector('#verdict[data-final="true"]');
  const ref = reference({ startValues: run.startValues, stopTime: 120, outputInterval: run.h });
  assert.equal(run.n, ref.rows);
  const shown = async (id) => ({ text: await page.textContent(id), value: await page.getAttribute(id, "data-value") });
  const aw = await shown("#v-aw");
  assert.equal(Number(aw.value), ref.last["comfort.seat.aw"], "a_w on the page is the FMU's, bit for bit");
  assert.equal(aw.text, ref.last["comfort.seat.aw"].toPrecision(4));
  for (const [id, name] of [["#v-vdv", "comfort.seat.vdv"], ["#v-mtvv", "comfort.seat.mtvv"], ["#v-cf", "comfort.seat.crestFactor"], ["#v-av", "comfort.overall"]]) {
    assert.equal(Number((await shown(id)).value), ref.last[name], name);
  }
  const reaction = ref.reaction[ref.last["comfort.reaction"] - 1];
  assert.equal((await page.textContent("#v-reaction")).replace(/\s/g, "").toLowerCase(), reaction.toLowerCase());
  // The seat PSD's √∫Wk²G df (page: Welch on the 10 ms samples, the standard's Wk) against the FMU's a_w (exact
  // filters on the 1 ms grid): same record, but Welch weights it by overlapping Hann windows (the first and last
  // 5 s count less), so on 120 s they differ by about 1 %; a wrong Wk or PSD scale is off by tens of %.
  const psdAw = await page.evaluate((id) => window.__vpg.plots.psdInfo[id], run.id);
  const rel = Math.abs(psdAw / ref.last["comfort.seat.aw"] - 1);
  console.log(`seat PSD on the page: sqrt(int Wk^2 G df) = ${psdAw.toPrecision(5)} m/s2, FMU a_w ${ref.last["comfort.seat.aw"].toPrecision(5)} (${(100 * rel).toFixed(2)} %)`);
  assert.ok(rel < 0.03, "the page's PSD and Wk do not reproduce the FMU's a_w within 3 %");
  // the scene moves: two pictures of it half a second apart differ
  await page.evaluate(() => { window.__vpg.state.t = 2; window.__vpg.state.playing = true; });
  const a = await page.locator("#scene").screenshot();
  await page.waitForTimeout(500);
  const b = await page.locator("#scene").screenshot();
  assert.notEqual(Buffer.compare(a, b), 0, "the scene did not change while playing");
  await page.selectOption("#camera", "side");
  await page.waitForTimeout(300);
  await shot(page, "side-camera.png", "#scene");
  await page.selectOption("#camera", "chase");
  await shot(page, "drive.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("A value the FMU refuses: its own sentence next to the field, and the page drives on", async () => {
  const { page, context, errors } = await openPage(browser, server.url);
  await setField(page, "tire.pressure", -1); // bar
  await page.fill("#stopTime", "5");
  await driveAndWait(page);
  const expected = reference({ refuse: { "tire.pressure": -1e5 } }).messages[0];
  await page.waitForFunction(() => document.querySelector('[data-error-for="tire.pressure"]').textContent.length > 0);
  assert.equal(await page.textContent('[data-error-for="tire.pressure"]'), expected);
  assert.ok(await page.locator(".field.bad [data-name='tire.pressure']").count());
  await shot(page, "refused.png", "#panel");
  await setField(page, "tire.pressure", 2.2);
  const run = await driveAndWait(page);
  assert.equal(run.status, "completed");
  assert.equal(run.startValues["tire.pressure"], 220000);
  assert.equal(await page.textContent('[data-error-for="tire.pressure"]'), "");
  assert.deepEqual(errors.filter((e) => !e.includes("favicon")), []);
  await context.close();
});

test("Lift-off: a wheel visibly leaves the road when the FMU says it does", async (t) => {
  if (!model.hasContact) {
    // Only an external FMU given on purpose may lack it; the FMU built from this tree must have it.
    const missing = "this FMU has no tire.front.inContact output";
    if (process.env.VEHICLE_RIDE_FMU_EXTERNAL === "1") {
      t.skip(`external FMU: ${missing}`);
      return;
    }
    assert.fail(`${missing}: the FMU built from this tree must have it (VEHICLE_RIDE_FMU_EXTERNAL=1 marks an`
      + " external FMU)");
  }
  const { page, context, errors } = await openPage(browser, server.url);
  await setField(page, "vehicle.speed", 110);
  await setField(page, "road.class", 6);
  await page.fill("#stopTime", "20");
  const run = await driveAndWait(page);
  assert.equal(run.status, "completed");
  // the middle of the longest time off the road, so the check does not sit on the instant of lift-off
  const found = await page.evaluate(() => {
    const r = window.__vpg.state.selected, t = r.col("time");
    let best = null;
    for (const which of ["front", "rear"]) {
      const c = r.col(`tire.${which}.inContact`);
      for (let i = 0; i < c.length; i++) {
        if (c[i] >= 0.5) continue;
        let j = i;
        while (j + 1 < c.length && c[j + 1] < 0.5) j++;
        if (!best || j - i > best.rows) best = { which, rows: j - i, t: t[Math.floor((i + j) / 2)] };
        i = j;
      }
    }
    return best;
  });
  assert.ok(found, "no lift-off on a class F road at 110 km/h");
  await page.selectOption("#camera", "side");
  await page.evaluate((t) => { window.__vpg.state.playing = false; window.__vpg.state.t = t; }, found.t);
  await page.waitForTimeout(300);
  const gap = await page.evaluate((w) => window.__vpg.scene.gaps[w], found.which);
  assert.ok(gap > 0, `the ${found.which} wheel is drawn on the road (gap ${gap}) while the FMU says it is airborne`);
  assert.match(await page.textContent("#contact"), new RegExp(`${found.which}.*off the road`));
  await shot(page, "lift-off.png", "#view");
  // and at the start, in contact, it touches the road
  await page.evaluate(() => { window.__vpg.state.t = 0; });
  await page.waitForTimeout(200);
  assert.equal(await page.evaluate((w) => window.__vpg.scene.gaps[w], found.which), 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test("Two tabs drive independently; overlay, CSV and PNG export", async () => {
  const tabs = [await openPage(browser, server.url), await openPage(browser, server.url)];
  for (const [i, { page }] of tabs.entries()) {
    await setField(page, "road.seed", 11 + i);
    await setField(page, "vehicle.speed", 50 + 20 * i);
    await page.fill("#stopTime", "40");
  }
  const runs = await Promise.all(tabs.map(({ page }) => driveAndWait(page)));
  for (const [i, run] of runs.entries()) {
    const ref = reference({ startValues: run.startValues, stopTime: 40, outputInterval: run.h });
    const aw = Number(await tabs[i].page.getAttribute("#v-aw", "data-value"));
    assert.equal(aw, ref.last["comfort.seat.aw"], `tab ${i}`);
    assert.equal(run.startValues["road.seed"], 11 + i);
  }
  const { page } = tabs[0];
  // a second run in the first tab, overlaid on the first, then both exported
  await setField(page, "suspension.front.stiffness", 60);
  await driveAndWait(page);
  await page.locator('#runTable tr[data-run="1"] input').check();
  assert.equal(await page.locator("#runTable tbody tr").count(), 2);
  assert.match(await page.textContent('#runTable tr[data-run="2"] .diff'), /front stiffness 60 kN\/m/);
  const [csv] = await Promise.all([page.waitForEvent("download"), page.click("#exportCsv")]);
  const text = readFileSync(await csv.path(), "utf8").trim().split("\n");
  const n = await page.evaluate(() => window.__vpg.state.selected.received);
  assert.equal(text.length, n + 1); // every row: the server's export, not the page's copy
  const header = text[0].split(","), last = text[n].split(",");
  assert.equal(header[0], "time");
  assert.equal(Number(last[header.indexOf("comfort.seat.aw")]), Number(await page.getAttribute("#v-aw", "data-value")));
  const [png] = await Promise.all([page.waitForEvent("download"), page.click("#exportPng")]);
  const bytes = readFileSync(await png.path());
  assert.deepEqual([...bytes.subarray(1, 4)].map((c) => String.fromCharCode(c)).join(""), "PNG");
  await png.saveAs(join(OUT, "comparison.png"));
  await shot(page, "overlay.png");
  for (const tab of tabs) { assert.deepEqual(tab.errors, []); await tab.context.close(); }
});

test("A closed tab stops its drive; Stop stops one", async () => {
  const healthJson = async () => (await fetch(server.url + "api/health")).json();
  const health = async () => (await healthJson()).drives;
  assert.equal(await health(), 0);
  const { page, context, errors } = await openPage(browser, server.url);
  await page.fill("#stopTime", "3600");
  await page.click("#drive");
  await page.waitForFunction(() => window.__vpg.state.selected?.n > 0);
  await page.click("#stop");
  await page.waitForFunction(() => window.__vpg.state.selected.status !== "running");
  const stopped = await page.evaluate(() => { const r = window.__vpg.state.selected; return { status: r.status, tLast: r.tLast, n: r.n }; });
  assert.equal(stopped.status, "stopped");
  assert.ok(stopped.tLast < 3600 - 0.01 && stopped.n < 360001, `Stop came after the drive had finished: ${JSON.stringify(stopped)}`);
  assert.equal(await page.isEnabled("#drive"), true);
  await page.click("#drive");
  await page.waitForFunction(() => window.__vpg.state.selected?.n > 0);
  assert.equal(await health(), 1);
  assert.deepEqual(errors, []);
  await context.close(); // the tab goes away mid-drive (an hour's drive takes about a minute here)
  const t0 = Date.now();
  while ((await health()) > 0 && Date.now() - t0 < 10000) await new Promise((r) => setTimeout(r, 50));
  assert.equal(await health(), 0, "the closed tab's drive is still running");
  const { lastEnd } = await healthJson();
  assert.equal(lastEnd.status, "stopped", "the closed tab's drive was not stopped");
  assert.ok(lastEnd.rows > 0 && lastEnd.rows < 360001, `the closed tab's drive ran to its end: ${JSON.stringify(lastEnd)}`);
});

test("Run library: save, reload, the run is there, compare with a new run, rename, delete", async () => {
  const { page, context, errors } = await openPage(browser, server.url);
  await setField(page, "road.seed", 21);
  await page.fill("#stopTime", "8");
  const first = await driveAndWait(page);
  assert.equal(first.status, "completed");
  const aw = Number(await page.getAttribute("#v-aw", "data-value"));
  await page.fill("#saveName", "seed 21");
  await page.fill("#saveNote", "before the stiffer front");
  await page.selectOption("#saveDecimation", "10");
  await page.click("#saveRun");
  await page.waitForSelector('#savedTable tbody tr');
  await page.reload();
  await page.waitForFunction(() => document.querySelector("#status")?.textContent.includes("press Drive"));
  const row = page.locator("#savedTable tbody tr");
  assert.equal(await row.count(), 1, "the saved run is not listed after a reload");
  assert.equal(await row.locator(".name").textContent(), "seed 21");
  assert.equal(await row.locator(".note").textContent(), "before the stiffer front");
  assert.match(await row.textContent(), /81 \/ 801/); // every 10th of 801 rows
  // a new run, then the saved one overlaid on it: its verdict is the first run's, bit for bit
  await setField(page, "road.seed", 21);
  await setField(page, "suspension.front.stiffness", 60);
  await page.fill("#stopTime", "8");
  const second = await driveAndWait(page);
  await row.locator(".compare").click();
  await page.waitForFunction(() => window.__vpg.state.runs.some((r) => r.status === "saved"));
  const saved = await page.evaluate(() => {
    const r = window.__vpg.state.runs.find((q) => q.status === "saved");
    return { id: r.id, overlay: r.overlay, aw: r.last("comfort.seat.aw"), n: r.n, label: r.label };
  });
  assert.equal(saved.aw, aw);
  assert.equal(saved.overlay, true);
  assert.equal(saved.n, 81);
  assert.equal(await page.evaluate(() => window.__vpg.state.selected.id), second.id, "the new run stays selected");
  assert.match(await page.textContent(`#runTable tr[data-run="${saved.id}"]`), /seed 21/);
  assert.ok(await page.locator(`#runTable tr[data-run="${saved.id}"] input`).isChecked());
  await shot(page, "library-compare.png");
  page.once("dialog", (d) => d.accept("seed 21, soft front"));
  await row.locator(".rename").click();
  await page.waitForFunction(() => document.querySelector("#savedTable .name")?.textContent === "seed 21, soft front");
  await row.locator(".delete").click();
  await page.waitForFunction(() => document.querySelectorAll("#savedTable tbody tr").length === 0);
  assert.deepEqual((await (await fetch(server.url + "api/runs")).json()).runs, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test("Saved runs outlive the server: saved on one, listed by the page of the next on the same --data", async () => {
  const first = await startServer();
  let second;
  try {
    const res = await fetch(first.url + "api/runs", { method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify({ name: "kept", note: "across a restart", decimation: 5, startValues: { "road.seed": 3 }, stopTime: 2, outputInterval: 0.01 }) });
    assert.equal(res.status, 201);
    const saved = await res.json();
    first.stop();
    second = await startServer(first.data);
    const { page, context, errors } = await openPage(browser, second.url);
    await page.waitForSelector("#savedTable tbody tr");
    assert.equal(await page.textContent("#savedTable .name"), "kept");
    assert.equal(await page.textContent("#savedTable .note"), "across a restart");
    assert.match(await page.textContent("#savedTable tbody tr"), /41 \/ 201 rows/);
    assert.match(await page.textContent("#savedTable tbody tr"), new RegExp(saved.last["comfort.seat.aw"].toPrecision(4)));
    assert.deepEqual(errors, []);
    await context.close();
  } finally {
    first.stop();
    second?.stop();
  }
});

test("A run longer than the page keeps: every 2nd row for the plots, the verdict and the CSV export whole", async () => {
  const { page, context, errors } = await openPage(browser, server.url);
  await page.fill("#stopTime", "251");
  await page.selectOption("#outputInterval", "0.005"); // 50 201 rows, more than the page's 50 000
  const run = await driveAndWait(page, 300000);
  assert.equal(run.status, "completed");
  const kept = await page.evaluate(() => { const r = window.__vpg.state.selected; return { n: r.n, stride: r.stride, received: r.received, lastTime: r.col("time")[r.n - 1] }; });
  assert.deepEqual(kept, { n: 25101, stride: 2, received: 50201, lastTime: 251 }); // rows 0, 2, …, 50 200
  assert.match(await page.textContent("#status"), /keeps every 2nd of its 50201 rows for the plots \(at most 50000\)/);
  await page.waitForSelector('#verdict[data-final="true"]');
  // the verdict is the run's last row; the export drives the run again and has every row (the Drive test ties
  // the streamed rows to a direct fmpy run)
  const [csv] = await Promise.all([page.waitForEvent("download"), page.click("#exportCsv")]);
  const text = readFileSync(await csv.path(), "utf8").trim().split("\n");
  assert.equal(text.length, 50202);
  const header = text[0].split(","), last = text[50201].split(",");
  assert.equal(Number(last[0]), 251);
  assert.equal(Number(last[header.indexOf("comfort.seat.aw")]), Number(await page.getAttribute("#v-aw", "data-value")));
  assert.deepEqual(errors, []);
  await context.close();
});

test("A server at its limit of drives says so next to the form; the page drives when a place is free", async () => {
  const one = await startServer(undefined, ["--max-drives", "1"]);
  try {
    const tabs = [await openPage(browser, one.url), await openPage(browser, one.url)];
    const [a, b] = tabs.map((t) => t.page);
    await a.fill("#stopTime", "3600");
    await a.click("#drive");
    await a.waitForFunction(() => window.__vpg.state.selected?.n > 0);
    await b.fill("#stopTime", "2");
    await driveAndWait(b);
    const sentence = await b.textContent("#generalError");
    assert.match(sentence, /as many as it takes at once \(--max-drives 1\)/);
    assert.match(await b.textContent("#status"), /--max-drives 1/);
    await a.click("#stop");
    await a.waitForFunction(() => window.__vpg.state.selected.status === "stopped");
    const run = await driveAndWait(b);
    assert.equal(run.status, "completed");
    for (const t of tabs) { assert.deepEqual(t.errors, []); await t.context.close(); }
  } finally {
    one.stop();
  }
});

test("Benchmark (printed, not asserted): Drive → first frame and → verdict; scene frame rate", async () => {
  const { page, context, errors } = await openPage(browser, server.url);
  const lines = [];
  const span = (xs) => (xs.length > 1 ? `${Math.min(...xs).toFixed(0)}–${Math.max(...xs).toFixed(0)}` : xs[0].toFixed(0));
  for (const [stop, repeats] of [[60, 3], [600, 2]]) {
    const rows = [], first = [], verdict = [];
    for (let k = 0; k < repeats; k++) {
      await page.fill("#stopTime", String(stop));
      await driveAndWait(page, 300000);
      await page.waitForSelector('#verdict[data-final="true"]');
      const t = await page.evaluate(() => {
        const r = window.__vpg.state.selected;
        return { first: r.tFirstFrame - r.tDrive, rows: r.tFirstRows - r.tDrive, verdict: r.tVerdict - r.tDrive };
      });
      rows.push(t.rows); first.push(t.first); verdict.push(t.verdict);
    }
    lines.push(`vpg benchmark: ${stop} s drive (${repeats} runs): Drive → first rows ${span(rows)} ms, → first frame ${span(first)} ms, → verdict ${span(verdict)} ms`);
  }
  await page.evaluate(() => { window.__vpg.state.t = 1; window.__vpg.state.playing = true; });
  const fps = await page.evaluate(() => window.__vpg.measureFps(3000));
  const size = await page.evaluate(() => { const c = document.querySelector("#scene canvas"); return `${c.width}×${c.height}`; });
  lines.push(`vpg benchmark: scene frame rate in headless Chromium (software GL), ${size} px: ${fps.toFixed(1)} frames/s`);
  console.log(lines.join("\n"));
  assert.deepEqual(errors, []);
  await context.close();
});
