"""`sumo-eacc plot RUN_DIR [--out DIR]`: the figures of a run, or of a compare folder with the
controllers overlaid.

RUN_DIR is a run folder (``summary.json`` and ``trace.parquet``/``.csv``, from ``sumo-eacc run``)
or a compare folder (``compare.json`` and ``runs/<controller>/``). Figures go to ``--out``
(default ``RUN_DIR/plots/``); with several buses (``--buses all``) one folder per bus plus
``fleet_overview.png`` and ``fleet_space_time.png``.
"""

from __future__ import annotations

DESCRIPTION = ("Draw the figures of a run folder (from 'sumo-eacc run') or of a compare folder (controllers "
               "overlaid): speed with the leader and v_ref, space-time diagram with the signal phases and bus "
               "stops, engine state and gear, traction/brake force, fuel rate and cumulative fuel (engine model "
               "and HBEFA4), and the gap with d_s/d_c while following. With several buses: one folder per bus "
               "and a fleet overview.")


def add_arguments(parser):
    parser.add_argument("dir", metavar="RUN_DIR",
                        help="a run folder (summary.json + trace) or a compare folder (compare.json + runs/)")
    parser.add_argument("--out", default=None, metavar="DIR", help="folder for the figures (default RUN_DIR/plots)")


def main(args) -> int:
    from .. import console
    from ..studies.plots import plot_folder   # the figures live in studies.plots

    figs = plot_folder(args.dir, args.out)
    for n in figs.notes:
        console.info(f"note: {n}")
    print(f"figures: {figs.out_dir}/ ({', '.join(str(p.relative_to(figs.out_dir)) for p in figs.files)})")
    return 0
