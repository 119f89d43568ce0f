"""The names and limits every command and study accepts, taken from where they are defined
(nothing re-listed here):

- controllers and peers: ``cosim.peers`` (``CONTROLLERS``, ``MPC_CONTROLLERS``, ``PEERS``,
  ``DEFAULT_COMPARE``, ``is_peer``);
- lead predictions: ``mpc.settings.PREDICTIONS``; the horizon range is ``MPCSettings``'s check;
- solvers: ``mpc.solvers`` (the MIQP, MIQCQP and convex solver tables), plus the CVXPY solvers
  the controller resolves itself (``mpc.controller._resolve_solver``: plain DAQP for the
  baseline's QP; HIGHS and ECOS are refused there with the reason);
- the bus mass: ``bus.params.BusParams`` (its plausible range, with the VECTO source of the
  default test mass).

``check_solver`` imports ``mpc.solvers`` (and CVXPY) only when a solver is named.
"""

from __future__ import annotations

from ..bus.params import BusParams
from ..cosim.peers import CONTROLLERS, DEFAULT_COMPARE, MPC_CONTROLLERS, PEERS, is_peer
from ..errors import InputError
from ..mpc.settings import FORMULATIONS, PREDICTIONS

__all__ = ["CONTROLLERS", "DEFAULT_COMPARE", "FORMULATIONS", "HORIZON_RANGE", "MASS_RANGE_KG", "MPC_CONTROLLERS",
           "MPC_ONLY_OPTIONS", "PEERS", "PREDICTIONS", "check_solver", "is_peer", "solver_names"]

#: (min, max) horizon N in steps, as ``mpc.settings.MPCSettings`` validates it
HORIZON_RANGE = (2, 60)
#: (min, max) bus test mass in kg: ``BusParams``'s plausible range
MASS_RANGE_KG = BusParams._LIMITS["mass_kg"]
#: run options that only the MPC controllers have (a peer refuses them)
MPC_ONLY_OPTIONS = ("horizon", "prediction", "solver", "solver_time_limit_ms", "realtime", "spat", "drive")
#: CVXPY solvers ``mpc.controller`` resolves by name besides the ``mpc.solvers`` tables
_CVXPY_ONLY = ("DAQP", "HIGHS", "ECOS")


def solver_names() -> tuple[str, ...]:
    """Every solver name a run accepts (``default`` = the fastest exact path installed)."""
    from ..mpc import solvers

    return ("default",) + tuple(dict.fromkeys(solvers.MIQP_SOLVERS + solvers.MIQCQP_SOLVERS
                                              + solvers.CONVEX_SOLVERS + _CVXPY_ONLY))


def check_solver(name, option: str = "--solver") -> str | None:
    """The solver's canonical name (``None`` for ``default`` or no solver); InputError when
    unknown. Whether it is installed and can solve the problem is the controller's check."""
    if name is None:
        return None
    names = solver_names()
    match = next((s for s in names if s.upper() == str(name).strip().upper()), None)
    if match is None:
        raise InputError(f"unknown solver {name!r}; choose from {', '.join(names)}")
    return None if match == "default" else match
