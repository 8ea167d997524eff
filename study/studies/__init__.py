"""The studies: PSD at the measured places, parametric study, speed sweep with measured comparison, and a general
parameter sweep with Monte Carlo over road seeds. Each builds RunSpecs, runs them through an Executor, and writes PNG
figures, CSV tables and one self-contained report.html into its folder. One module per study, what they share in
`common`; the names the CLI and the tests import are re-exported here."""

from .common import Settings
from .parametric import parametric_study
from .psd import psd_study
from .speed_sweep import speed_sweep_study
from .sweep import parse_param, sweep_study

__all__ = ["Settings", "parametric_study", "parse_param", "psd_study", "speed_sweep_study", "sweep_study"]
