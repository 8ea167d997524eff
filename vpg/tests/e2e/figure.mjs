// Regenerates the README's screenshot (docs/figures/vpg.png): two runs on a class D road, the stiffer one selected
// and the default overlaid, paused mid-run. Usage: node vpg/tests/e2e/figure.mjs [out.png]
import { join } from "node:path";
import { startServer, launch, openPage, setField, driveAndWait, ROOT } from "./harness.mjs";

const out = process.argv[2] || join(ROOT, "docs", "figures", "vpg.png");
const server = await startServer();
const browser = await launch();
try {
  const { page, errors } = await openPage(browser, server.url);
  await page.setViewportSize({ width: 1600, height: 1000 });
  await setField(page, "vehicle.speed", 70);
  await setField(page, "road.class", 4);
  await page.fill("#stopTime", "60");
  await driveAndWait(page);
  await setField(page, "suspension.front.stiffness", 65);
  await setField(page, "suspension.rear.stiffness", 52);
  await driveAndWait(page);
  await page.locator('#runTable tr[data-run="1"] input').check();
  await page.evaluate(() => { const s = window.__vpg.state; s.playing = false; s.t = 17.3; });
  await page.waitForTimeout(800);
  await page.screenshot({ path: out });
  if (errors.length) throw new Error(errors.join("\n"));
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  server.stop();
}
