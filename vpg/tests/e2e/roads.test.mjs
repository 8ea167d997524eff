// Browser test of the road picker: the Belgian block from the FMU's resources/ drives, with border mode Repeat unless
// the user picks another and a note saying how long its data are, and is drawn as its mesh;
// an upload the FMU cannot read is refused with its sentence at the field. Any console error fails, but the refused upload's own 400.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { startServer, launch, openPage, setField, driveAndWait, OUT } from "./harness.mjs";

const FIELD = "road.crg.file";
let server, browser;
before(async () => {
  server = await startServer();
  browser = await launch();
});
after(async () => {
  await browser?.close();
  server?.stop();
});

test("Road picker: the Belgian block drives; an upload that is not CRG is refused at the field", async () => {
  const { page, context, errors } = await openPage(browser, server.url);
  const model = await (await fetch(server.url + "api/model")).json();
  const generator = model.groups.flatMap((g) => g.fields).find((f) => f.name === "road.generator");
  const border = model.groups.flatMap((g) => g.fields).find((f) => f.name === "road.crg.borderMode");
  const mode = (name) => String(border.items.find((i) => i.name === name).value);
  const borderField = page.locator('[data-name="road.crg.borderMode"]');
  assert.equal(await borderField.inputValue(), String(border.start), "the FMU's border mode before a CRG road");
  await setField(page, "road.generator", generator.items.find((i) => i.name === "OpenCRG").value);
  // the FMU's own Belgian block (file ""): Repeat, and the note says how long the data are
  assert.equal(await borderField.inputValue(), mode("Repeat"));
  const note = page.locator(`[data-road-note="${FIELD}"]`);
  await page.waitForFunction((s) => document.querySelector(s).textContent.includes("m of data"), `[data-road-note="${FIELD}"]`);
  assert.match(await note.textContent(), /^belgian block: 10 m of data \(u 730 … 740 m\), .* s at .*; beyond it, Repeat: the data again, end to end\.$/);
  await setField(page, FIELD, "resources/opencrg/belgian_block.crg");
  assert.equal(await borderField.inputValue(), mode("Repeat"));
  await page.fill("#stopTime", "2");
  const run = await driveAndWait(page);
  assert.equal(run.status, "completed");
  assert.equal(run.startValues[FIELD], "resources/opencrg/belgian_block.crg");
  assert.equal(run.startValues["road.crg.borderMode"], Number(mode("Repeat")));
  // a border mode the user picks stays, whatever road is picked after it
  await setField(page, "road.crg.borderMode", mode("Reflect"));
  await setField(page, FIELD, "");
  await setField(page, FIELD, "resources/opencrg/belgian_block.crg");
  assert.equal(await borderField.inputValue(), mode("Reflect"));
  assert.match(await note.textContent(), /beyond it, Reflect: the data mirrored at its ends\.$/);
  // the surface is drawn as a mesh of cross × long sections, the server's grid, with the wheel track on it
  await page.waitForFunction(() => window.__vpg.scene.surface);
  const drawn = await page.evaluate(() => {
    const s = window.__vpg.scene;
    return { vertices: s.surface.mesh.geometry.attributes.position.count, strip: s.road.visible, track: s.surface.track.visible };
  });
  const grid = await (await fetch(server.url + "api/roads/surface?name=resources/opencrg/belgian_block.crg")).json();
  assert.equal(drawn.vertices, grid.u.length * grid.v.length);
  assert.ok(grid.v.length > 2 && !drawn.strip && drawn.track, JSON.stringify(drawn));
  await page.waitForTimeout(500);
  await page.screenshot({ path: join(OUT, "road-belgian-block.png") });
  await page.locator(`[data-upload-for="${FIELD}"]`).setInputFiles({
    name: "notes.txt", mimeType: "text/plain", buffer: Buffer.from("these are not the heights of a road\n"),
  });
  const at = `[data-error-for="${FIELD}"]`;
  await page.waitForFunction((s) => document.querySelector(s).textContent.length > 0, at);
  const sentence = await page.textContent(at);
  assert.match(sentence, /^The uploaded file is not a road the model can read: /);
  const listed = await (await fetch(server.url + "api/roads")).json();
  assert.deepEqual(listed.roads.map((r) => r.source), ["resources"]);
  await page.screenshot({ path: join(OUT, "road-upload-refused.png") });
  assert.deepEqual(errors.filter((e) => !e.includes("favicon") && !e.includes("400 (Bad Request)")), []);
  await context.close();
});
