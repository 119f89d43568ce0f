"""Figures from run traces: vehicle following (paper Fig. 6), space-time diagram with signal
phases and bus stops (Fig. 7a), fuel rate (Fig. 7b), speed, and the engine map (Fig. 3); and the
figures of ``sumo-eacc plot`` for any run (``folders``): speed with the leader and v_ref,
space-time, engine state and gear, traction/brake force, fuel rate and cumulative fuel (engine
model and HBEFA4), gap with d_s/d_c, and a fleet overview. Each takes ``series`` (label -> one
vehicle's trace), so the same figure shows one run or several controllers overlaid.

Modules by figure family: ``common`` (colours, ``PlotResult``, saving, one vehicle's trace),
``lights`` (signal phases and bus stops from the net/additional files), ``space_time``,
``series`` (following, speed, fuel, engine and gear, forces, gap), ``engine`` (Fig. 3),
``folders`` (the figure sets of a run or compare folder).

Everything here reads plain traces (``cosim.record`` columns) and files (net / additional XML);
nothing starts SUMO. Every ``plot_*`` writes one PNG atomically and returns a ``PlotResult``
with the axes' titles and labels (so tests can check that each axis is labelled).

Common route coordinate
-----------------------
``distance_m`` in a trace counts from each vehicle's own departure. The space-time diagram
needs one coordinate for the bus, the baseline and the lead: ``route_pos_m`` = distance from the
start of the vehicle's first edge (``lane_pos_m − distance_m`` on that edge is the departure
position). Vehicles whose routes start on the same edge (every scenario in ``networks/``) then
share the axis.

Signal phases
-------------
Fixed-time programs are re-read from the net file and the additional files (the last program
loaded for a light is the one SUMO runs) and evaluated exactly: the state at time t is the
program at ``(t − offset) mod cycle`` (SUMO ≥ 1.x; checked against the trace, see
``LightSchedule.agreement``). The bus's link index comes from the net's ``<connection tl=..>``
for the edge the bus approached on and the edge it left on. A light whose program is not static
(actuated, ...) is drawn only where the trace observed it (``next_tls_state`` while the bus
approached it): ``source = "trace"``.
"""

from .common import (SERIES_COLORS, STATE_COLORS, PlotResult, _save, _title, color_for, data_note, rms_jerk,
                     vehicle_trace, with_route_pos)
from .engine import plot_engine, plot_engine_map
from .folders import KINDS, Figures, plot_compare, plot_folder, plot_run
from .lights import (LightSchedule, StopMark, bus_stop_marks, light_schedules, program_intervals, signal_class,
                     sumocfg_files)
from .series import plot_engine_gear, plot_following, plot_forces, plot_fuel_rate, plot_gap, plot_speed
from .space_time import plot_fleet_overview, plot_space_time, space_time_figure

__all__ = ["Figures", "KINDS", "LightSchedule", "PlotResult", "SERIES_COLORS", "STATE_COLORS", "StopMark", "_save",
           "_title", "bus_stop_marks", "color_for", "data_note", "light_schedules", "plot_compare",
           "plot_engine", "plot_engine_gear", "plot_engine_map", "plot_fleet_overview", "plot_folder",
           "plot_following", "plot_forces", "plot_fuel_rate", "plot_gap", "plot_run", "plot_space_time",
           "plot_speed", "program_intervals", "rms_jerk", "signal_class", "space_time_figure", "sumocfg_files",
           "vehicle_trace", "with_route_pos"]
