"""aligncheck: vertical-alignment checking of road designs (JTG D20-2017 and scenic roads)."""

__version__ = "0.1.0"
