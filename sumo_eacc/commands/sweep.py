"""`sumo-eacc sweep` (not implemented yet)."""

from ..errors import InputError


def add_arguments(parser):
    parser.add_argument("rest", nargs="*")


def main(args):
    raise InputError("'sweep' is not implemented yet")
