"""`sumo-eacc report` (not implemented yet)."""

from ..errors import InputError


def add_arguments(parser):
    parser.add_argument("rest", nargs="*")


def main(args):
    raise InputError("'report' is not implemented yet")
