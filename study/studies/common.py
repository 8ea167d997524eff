"""What the studies share: the CLI settings every study reads and small helpers on a run's result."""

from __future__ import annotations

from dataclasses import dataclass

from .. import analysis as an

KMH = 1 / 3.6
L_DEFAULT = 1.19 + 1.41


@dataclass
class Settings:
    """What every study shares (CLI options)."""

    duration: float | None = None  # None: the study's default
    interval: float = 0.005  # s; ≤ 5 ms so that the 25 Hz engine line and the Wk band are resolved
    nperseg: int = 4096  # Welch segment at 200 Hz: Δf = 0.0488 Hz, 20.5 s
    overlap: float = 0.5
    window: str = "hann"
    settle: float = 3.0
    seeds: int | None = None  # None: the study's default

    def welch(self, x, fs):
        return an.welch_psd(x, fs, nperseg=self.nperseg, overlap=self.overlap, window=self.window)

    def welch_text(self, fs) -> str:
        n = self.nperseg
        return (f"Welch PSD: {self.window} window, {n}-sample segments ({n / fs:.2f} s, Δf = {fs / n:.4f} Hz), "
                f"{self.overlap:.0%} overlap, mean removed per segment, one-sided density; the first {self.settle:g} s "
                "of each run (start from rest) are left out.")


def _series_after(r, name, settle):
    t = r["series"]["time"]
    return r["series"][name][t >= settle - 1e-9]


def _fs(r):
    t = r["series"]["time"]
    return 1.0 / float(t[1] - t[0])


def _failed(results):
    return [{"run": r["key"], "error": r["error"]} for r in results if not r["ok"]]
