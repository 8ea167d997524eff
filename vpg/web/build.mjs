// Bundle the page into dist/ (no network needed when it is used): esbuild for the JS, copies for HTML and CSS.
import { build } from "esbuild";
import { cpSync, mkdirSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const dist = join(here, "dist");
mkdirSync(dist, { recursive: true });
await build({
  entryPoints: [join(here, "src", "main.js")],
  bundle: true,
  format: "esm",
  target: ["chrome120", "firefox120"],
  minify: true,
  sourcemap: true,
  outfile: join(dist, "app.js"),
  logLevel: "warning",
});
cpSync(join(here, "src", "index.html"), join(dist, "index.html"));
cpSync(join(here, "src", "style.css"), join(dist, "style.css"));
cpSync(join(here, "node_modules", "uplot", "dist", "uPlot.min.css"), join(dist, "uPlot.min.css"));
console.log(`vpg web: bundled into ${dist}`);
