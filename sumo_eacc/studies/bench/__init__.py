"""The closed-loop solver benchmark (``sumo-eacc bench``): ``replay`` (the recording of corridor
steps, one formulation x horizon replayed by every solver, exactness against the reference)
and ``suite`` (every formulation and horizon, the result document)."""

from .replay import (HORIZONS, SCORE_VIOLATION_MAX, ExactValue, cache_dir, decode, encode, record_observations,
                     recording_path, rel_gap, replay)
from .suite import PAPER_MS, BenchConfig, machine, run_bench

__all__ = ["BenchConfig", "ExactValue", "HORIZONS", "PAPER_MS", "SCORE_VIOLATION_MAX", "cache_dir", "decode",
           "encode", "machine", "record_observations", "recording_path", "rel_gap", "replay", "run_bench"]
