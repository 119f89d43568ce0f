"""`sumo-eacc bench` (not implemented yet)."""

from ..errors import InputError


def add_arguments(parser):
    parser.add_argument("rest", nargs="*")


def main(args):
    raise InputError("'bench' is not implemented yet")
