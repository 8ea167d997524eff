// The page's run store alone (no browser): bounded rows, thinned by halves, last row whole.
import { test } from "node:test";
import assert from "node:assert/strict";
import { Run, MAX_ROWS } from "../../web/src/runs.js";

// A run of `total` rows of (time = i h, index = i), streamed in chunks as the server sends them.
function stream(total, h, chunk = 2000) {
  const run = new Run(1, "", (total - 1) * h, h);
  run.init(["time", "index"], {}, {});
  for (let i0 = 0; i0 < total; i0 += chunk) {
    const n = Math.min(chunk, total - i0), rows = new Float64Array(2 * n);
    for (let r = 0; r < n; r++) { rows[2 * r] = (i0 + r) * h; rows[2 * r + 1] = i0 + r; }
    run.append(rows);
  }
  return run;
}

test("a run shorter than the bound keeps every row", () => {
  const run = stream(MAX_ROWS, 0.01);
  assert.equal(run.n, MAX_ROWS);
  assert.equal(run.stride, 1);
  assert.deepEqual(Array.from(run.col("index").subarray(0, 3)), [0, 1, 2]);
});

test("a longer run keeps every stride-th row, evenly, at most MAX_ROWS, and its last row whole", () => {
  const total = 3600 * 100 + 1; // an hour at 10 ms
  const run = stream(total, 0.01);
  // halved at 50 000, 100 000 (every 2nd), 200 000 (every 4th): every 8th row of 360 001
  assert.equal(run.stride, 8);
  assert.equal(run.n, Math.ceil(total / 8));
  assert.ok(run.n <= MAX_ROWS);
  const index = run.col("index");
  for (let j = 0; j < run.n; j++) if (index[j] !== 8 * j) assert.fail(`row ${j} is received row ${index[j]}, not ${8 * j}`);
  assert.equal(run.received, total);
  assert.equal(run.last("index"), total - 1); // 360 000 is a multiple of 8, but the last row is kept whatever
  assert.equal(run.tLast, (total - 1) * 0.01);
  assert.equal(run.h, 0.08);
  // index is linear in time: interpolating between kept rows gives a dropped row's value back
  assert.equal(run.at("index", 0.04), 4);
});

test("the last row is kept when it is not on the thinned grid", () => {
  const run = stream(MAX_ROWS + 3, 0.01); // halved once: every 2nd row; the last, 50 002, is on that grid
  assert.equal(run.stride, 2);
  assert.equal(run.last("index"), MAX_ROWS + 2);
  const run2 = stream(MAX_ROWS + 2, 0.01);
  assert.equal(run2.last("index"), MAX_ROWS + 1); // odd: not among the kept rows, still the verdict's row
  assert.equal(run2.col("index")[run2.n - 1], MAX_ROWS);
});
