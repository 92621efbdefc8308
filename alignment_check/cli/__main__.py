"""``python -m alignment_check.cli``: the command line (the same as ``aligncheck``)."""

from . import entry

if __name__ == "__main__":
    entry()
