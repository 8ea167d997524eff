// Seat PSD (Welch: Hann window, 50 % overlap) and the ISO 2631-1 Wk weighting magnitude.
import FFT from "fft.js";

// ISO 2631-1 Table A.2, Wk: band limits f1, f2 (Q 1/√2), a-v transition f3, f4, Q4, upward step f5, Q5, f6, Q6.
const WK = { f1: 0.4, f2: 100, f3: 12.5, f4: 12.5, q4: 0.63, f5: 2.37, q5: 0.91, f6: 3.35, q6: 0.91 };

// |H(j 2π f)| of a rational s-polynomial ratio given as coefficient lists (highest power first).
function polyAt(c, w) {
  let re = 0, im = 0; // evaluate at s = j w by Horner
  for (const a of c) { const r = -im * w + a; im = re * w; re = r; }
  return [re, im];
}
function mag(num, den, w) {
  const [a, b] = polyAt(num, w), [c, d] = polyAt(den, w);
  return Math.hypot(a, b) / Math.hypot(c, d);
}

export function wk(f) {
  const w = 2 * Math.PI * f, q1 = Math.SQRT1_2, W = (x) => 2 * Math.PI * x;
  const w1 = W(WK.f1), w2 = W(WK.f2), w3 = W(WK.f3), w4 = W(WK.f4), w5 = W(WK.f5), w6 = W(WK.f6);
  const hh = mag([1, 0, 0], [1, w1 / q1, w1 * w1], w);
  const hl = mag([w2 * w2], [1, w2 / q1, w2 * w2], w);
  const ht = mag([w4 * w4 / w3, w4 * w4], [1, w4 / WK.q4, w4 * w4], w);
  // Hs = (ω5/ω6)² (1 + p/(Q5 ω5) + p²/ω5²)/(1 + p/(Q6 ω6) + p²/ω6²): gain (f5/f6)² below the step, 1 above
  const hs = mag([1, w5 / WK.q5, w5 * w5], [1, w6 / WK.q6, w6 * w6], w);
  return hh * hl * ht * hs;
}

// One-sided PSD of x (sampling interval dt): { f, g } with g in (unit)²/Hz.
export function welch(x, dt, segment = 1024) {
  let n = segment;
  while (n > x.length && n > 16) n >>= 1;
  if (x.length < n) return { f: [], g: [] };
  const fft = new FFT(n), win = new Float64Array(n), buf = new Float64Array(n), out = fft.createComplexArray();
  let s2 = 0;
  for (let i = 0; i < n; i++) { win[i] = 0.5 - 0.5 * Math.cos((2 * Math.PI * i) / n); s2 += win[i] * win[i]; }
  const half = n / 2, g = new Float64Array(half + 1);
  let segments = 0;
  for (let start = 0; start + n <= x.length; start += n / 2) {
    let mean = 0;
    for (let i = 0; i < n; i++) mean += x[start + i];
    mean /= n;
    for (let i = 0; i < n; i++) buf[i] = (x[start + i] - mean) * win[i];
    fft.realTransform(out, buf);
    for (let k = 0; k <= half; k++) g[k] += out[2 * k] ** 2 + out[2 * k + 1] ** 2;
    segments++;
  }
  const scale = (2 * dt) / (s2 * segments);
  const f = [], gg = [];
  for (let k = 1; k <= half; k++) { f.push(k / (n * dt)); gg.push(g[k] * (k === half ? scale / 2 : scale)); }
  return { f, g: gg };
}

// a_w from the PSD: sqrt(∫ Wk² G df).
export function awFromPsd({ f, g }) {
  if (f.length < 2) return NaN;
  const df = f[1] - f[0];
  let s = 0;
  for (let i = 0; i < f.length; i++) s += wk(f[i]) ** 2 * g[i] * df;
  return Math.sqrt(s);
}
