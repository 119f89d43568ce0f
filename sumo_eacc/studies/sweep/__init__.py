"""Scenario studies: a Cartesian grid of co-simulation runs, each in a fresh process, resumable.

API
---
``load_study(path) -> Study``            parse + validate a study TOML (InputError, one line)
``expand_grid(grid, until_cap) -> list``  canonical run configs (deduplicated, in grid order)
``run_id(config) -> str``                 12 hex chars of sha256 of the canonical sorted JSON
``run_study(study, out_dir, ...)``        execute what is missing, write results + study.json
``collect_results(study, out_dir)``       the results table (one row per run) from the run folders
``execute_run(payload) -> dict``          one run in a fresh ``python -m sumo_eacc.studies.sweep``
                                          subprocess (the unit of work of both backends)

Modules: ``schema`` (study TOML, validators, canonical configs and run ids), ``execute``
(child processes, signals, lock, Dask, ``run_study``), ``child`` (the run process: a
``RunRequest`` for ``studies.runner.run_one``), ``state`` (run folders), ``results`` (the
table); SUMO input variants are ``studies.variants``.

Layout of ``DIR``::

    DIR/study.json               provenance: versions, study config, sessions, throughput
    DIR/results.parquet|.csv     one row per run (written atomically)
    DIR/runs/<run_id>/           run.json (config + timing), summary.json, trace.parquet, log.txt
    DIR/runs/<run_id>/           ... or failed.json + run.json + log.txt for a failed run
    DIR/runs/.tmp-<run_id>-*     a run in progress (renamed into place when complete)
    DIR/variants/<run_id>/       SUMO input variant of a run with dwell_s/offset_shift_s/demand_scale

A run folder appears in one ``os.rename`` when the run is complete, so a killed sweep leaves
only complete runs (plus stale ``.tmp-*`` folders, removed by the next sweep). Rerunning the
same command skips every run whose ``summary.json`` is present and valid and retries failed ones.

Run parameters that SUMO's files define (``dwell_s``, ``offset_shift_s``, ``demand_scale``) are
applied by writing a *variant* of the scenario into ``DIR/variants/<run_id>/``
(``studies.variants``: a sumocfg that points at the original files, plus modified copies of
only the files that change). ``mass_kg`` goes to the run as
``BusParams(mass_kg=…)``: the MPC plans with it and the fuel accounting uses it (``sumo-eacc run
--mass-kg``, ``RunOptions.bus_params``).
"""

from .child import child_main, request_for
from .execute import SweepReport, check_dask_address, execute_run, run_study
from .results import (DECOMPOSITION_COLUMNS, INT_COLUMNS, LIVENESS_COLUMNS, METRIC_COLUMNS, RESULT_COLUMNS,
                      add_savings, collect_results, read_results, write_results)
from .schema import (CONTROLLERS, DEFAULTS, ID_LEN, MAX_RUNS, MPC_ONLY, PEERS, PREDICTIONS, RUN_KEYS, STUDY_KEYS,
                     VALIDATORS, Study, StudyRun, canonical, canonical_json, expand_grid, load_study,
                     reference_config, resolve_scenario, run_id)
from .state import read_json, run_state

__all__ = ["CONTROLLERS", "DECOMPOSITION_COLUMNS", "DEFAULTS", "ID_LEN", "INT_COLUMNS", "LIVENESS_COLUMNS",
           "MAX_RUNS", "METRIC_COLUMNS", "MPC_ONLY", "PEERS", "PREDICTIONS", "RESULT_COLUMNS", "RUN_KEYS",
           "STUDY_KEYS", "Study", "StudyRun", "SweepReport", "VALIDATORS", "add_savings", "canonical",
           "canonical_json", "check_dask_address", "child_main", "collect_results", "execute_run", "expand_grid",
           "load_study", "read_json", "read_results", "reference_config", "request_for", "resolve_scenario",
           "run_id", "run_state", "run_study", "write_results"]
