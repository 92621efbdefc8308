"""``python -m alignment_check``: the command line (the same as ``aligncheck``)."""

from .cli import entry

if __name__ == "__main__":
    entry()
