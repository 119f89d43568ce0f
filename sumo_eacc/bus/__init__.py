"""Bus physics (issue 2): no SUMO, no solver at run time (CVXPY only to fit the per-gear maps).

- ``params.BusParams`` — the bus, SI units, a source per default.
- ``resistance`` — eqs. 3-7: rolling, grade, aero (exact and linearized), safety gaps.
- ``engine.EngineMap`` / ``load_engine_map`` — ADVISOR FC_CI60 scaled (eq. 10) or built-in Willans.
- ``gearbox`` — engine operating point per gear, launch slip, best-efficiency gear rule.
- ``fit.GearFit`` / ``fit_gears`` — per-gear convex quadratic f_app (kW, v in m/s, F in kN).
- ``model.BusModel`` / ``load_bus_model`` — all of the above, built once per process.
- ``fuel.step_fuel`` / ``evaluate_trace`` — backward QSS fuel evaluation.
"""
