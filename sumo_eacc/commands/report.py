"""`sumo-eacc report DIR`: aggregate a sweep folder into DIR/report.md and PNG plots."""

from __future__ import annotations


def add_arguments(parser):
    parser.add_argument("dir", metavar="DIR", help="a sweep folder (with results.parquet and study.json)")


def main(args) -> int:
    from ..studies.report import build_report

    files = build_report(args.dir)
    for name in files:
        print(files[name])
    return 0
